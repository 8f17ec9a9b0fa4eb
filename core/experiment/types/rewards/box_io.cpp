#include "experiment/types/rewards/box_io.h"

#include <algorithm>
#include <stdexcept>

#include "experiment/experiment.h"
#include "experiment/json/json_document.h"
#include "experiment/json/value_checks.h"
#include "rollout/plant.h"

namespace bps::internal {

namespace {

std::string StateList(const Plant& plant) {
  std::string list;
  for (const std::string& name : plant.state_names()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

std::vector<BoxBoundSpec> ReadBox(const Json& json, const std::string& path) {
  const ObjectFields fields(json, path);
  std::vector<BoxBoundSpec> box;
  for (const auto& [state, value] : json.items()) {
    const std::string bound_path = JoinPath(path, state);
    if (!value.is_array() || value.size() != 2) {
      throw ExperimentError(bound_path, "expected [lower, upper], got " + Describe(value));
    }
    box.push_back({state, ReadNumber(value[0], IndexPath(bound_path, 0)),
                   ReadNumber(value[1], IndexPath(bound_path, 1))});
  }
  return box;
}

Json BoxToJson(const std::vector<BoxBoundSpec>& box) {
  Json json = Json::object();
  for (const BoxBoundSpec& bound : box) json[bound.state] = {bound.lower, bound.upper};
  return json;
}

int StateIndex(const Plant& plant, const std::string& name) {
  const std::vector<std::string> names = plant.state_names();
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

void CheckStateName(const std::string& name, const Plant& plant, const std::string& path) {
  if (StateIndex(plant, name) < 0) {
    throw ExperimentError(path, "unknown state '" + name + "' (states: " + StateList(plant) + ")");
  }
}

void CheckBox(const std::vector<BoxBoundSpec>& box, bool required, const Plant& plant,
              const std::string& reward_type) {
  const std::string path = "reward.box";
  if (required && box.empty()) {
    const char* article = reward_type.front() == 'i' || reward_type.front() == 'a' ? "an " : "a ";
    throw ExperimentError(path, article + reward_type +
                                    " reward needs at least one bound, e.g. {\"" +
                                    plant.state_names().front() + "\": [-1, 1]}");
  }
  for (std::size_t i = 0; i < box.size(); ++i) {
    const BoxBoundSpec& bound = box[i];
    CheckStateName(bound.state, plant, path);
    for (std::size_t j = 0; j < i; ++j) {
      if (box[j].state == bound.state) {
        throw ExperimentError(path, "state '" + bound.state + "' is bounded twice");
      }
    }
    const std::string bound_path = path + "." + bound.state;
    CheckFiniteNumber(bound.lower, IndexPath(bound_path, 0));
    CheckFiniteNumber(bound.upper, IndexPath(bound_path, 1));
    if (!(bound.lower < bound.upper)) {
      throw ExperimentError(bound_path, "the lower bound " + FormatNumber(bound.lower) +
                                            " must be below the upper bound " +
                                            FormatNumber(bound.upper));
    }
  }
}

StateBox MakeStateBox(const std::vector<BoxBoundSpec>& box, const Plant& plant) {
  StateBox result;
  for (const BoxBoundSpec& bound : box) {
    const int index = StateIndex(plant, bound.state);
    if (index < 0) throw std::invalid_argument("unknown state '" + bound.state + "'");
    result.bounds.push_back({index, bound.lower, bound.upper});
  }
  return result;
}

}  // namespace bps::internal

#include "experiment/types/descriptors.h"

namespace bps::internal {

const Json* FindOrRequire(const ObjectFields& fields, const std::string& key, bool has_default,
                          const PlantType& plant) {
  const Json* value = fields.Find(key);
  if (value == nullptr && !has_default) {
    fields.Require(key, std::string("required for a ") + plant.name() + " plant (no default)");
  }
  return value;
}

}  // namespace bps::internal
