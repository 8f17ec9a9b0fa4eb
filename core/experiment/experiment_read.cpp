// ParseExperiment and LoadExperimentFile: JSON to an Experiment with the defaults filled in,
// then ValidateExperiment. Each section is read by its type's descriptor (types/registry.h);
// reading checks JSON types and unknown keys, and ranges, sizes and definiteness are the
// validator's, so that experiments built in code get the same checks.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "experiment/experiment.h"
#include "experiment/json/json_document.h"
#include "experiment/json/json_fields.h"
#include "experiment/reference_figure_json.h"
#include "experiment/types/registry.h"
#include "rollout/plant.h"

namespace bps {

namespace {

using internal::Json;
using internal::ObjectFields;
using internal::ReadInt;
using internal::ReadNumber;
using internal::ReadString;

// An experiment file is a few kilobytes; this only stops `bps run /dev/zero` from eating memory.
constexpr std::size_t kMaxFileBytes = 16u << 20;

const Json& EmptyObject() {
  static const Json empty = Json::object();
  return empty;
}

// The object at `key`, or {} when absent (every field inside then takes its default).
const Json& ObjectOrEmpty(const ObjectFields& fields, const std::string& key) {
  const Json* value = fields.Find(key);
  return value == nullptr ? EmptyObject() : *value;
}

// The section's type name: its "type" key, or `fallback` when absent.
std::string ReadTypeName(const ObjectFields& fields, const std::string& fallback) {
  const Json* value = fields.Find("type");
  return value == nullptr ? fallback : ReadString(*value, fields.PathOf("type"));
}

// "groups": ["thesis-5.2-quadratic", ...]; the validator checks the names.
std::vector<std::string> ReadGroups(const Json& json) {
  if (!json.is_array()) {
    throw ExperimentError("groups", "expected an array of group names (strings), got " +
                                        internal::Describe(json));
  }
  std::vector<std::string> groups;
  for (std::size_t i = 0; i < json.size(); ++i) {
    groups.push_back(ReadString(json[i], internal::IndexPath("groups", i)));
  }
  return groups;
}

Experiment ReadExperiment(const Json& document) {
  if (!document.is_object()) {
    throw ExperimentError("", "expected an experiment (a JSON object {...}) at the top level, "
                              "got " + internal::Describe(document));
  }
  const ObjectFields fields(document, "");
  fields.RejectUnknownKeys({"name", "description", "groups", "reference", "plant", "policy",
                            "reward", "horizon", "gamma", "kappa", "seed", "algorithm"});
  Experiment experiment;
  const Json* value = nullptr;
  if ((value = fields.Find("name"))) experiment.name = ReadString(*value, "name");
  if ((value = fields.Find("description"))) {
    experiment.description = ReadString(*value, "description");
  }
  if ((value = fields.Find("groups"))) experiment.groups = ReadGroups(*value);
  if ((value = fields.Find("reference"))) experiment.reference = internal::ReadReference(*value);

  const ObjectFields plant_fields(
      fields.Require("plant", "required, e.g. {\"type\": \"cart_pole\"}"), "plant");
  std::string known;
  for (const std::string& name : internal::NamesOf(internal::PlantTypes())) {
    known += (known.empty() ? "" : ", ") + name;
  }
  const std::string plant_name = ReadString(
      plant_fields.Require("type", "required (known: " + known + ")"), "plant.type");
  const PlantType& plant = internal::FindPlantType(plant_name);
  experiment.plant = plant.Read(plant_fields);

  const ObjectFields policy_fields(ObjectOrEmpty(fields, "policy"), "policy");
  const PolicyType& policy =
      internal::FindPolicyType(ReadTypeName(policy_fields, "linear_gaussian"));
  experiment.policy = policy.Read(policy_fields);

  const ObjectFields reward_fields(ObjectOrEmpty(fields, "reward"), "reward");
  experiment.reward = internal::FindRewardType(ReadTypeName(reward_fields, "quadratic"))
                          .Read(reward_fields, plant);

  if ((value = fields.Find("horizon"))) experiment.horizon = ReadInt(*value, "horizon");
  if ((value = fields.Find("gamma"))) experiment.gamma = ReadNumber(*value, "gamma");
  if ((value = fields.Find("kappa"))) experiment.kappa = ReadNumber(*value, "kappa");
  if ((value = fields.Find("seed"))) experiment.seed = internal::ReadUnsigned(*value, "seed");

  const ObjectFields algorithm_fields(ObjectOrEmpty(fields, "algorithm"), "algorithm");
  AlgorithmContext context;
  context.plant = &plant;
  context.policy = &policy;
  context.parameter_dim =
      policy.ParameterDim(experiment.policy, plant.Dimensions(experiment.plant));
  experiment.algorithm = internal::FindAlgorithmType(ReadTypeName(algorithm_fields, "pmmh"))
                             .Read(algorithm_fields, context);
  return experiment;
}

// Lists box bounds in the plant's state order, whatever order the file used, so that an
// experiment compares equal to its written-out and re-read self.
void SortBox(Experiment& experiment) {
  std::vector<BoxBoundSpec>* box =
      internal::FindRewardType(experiment.reward.type()).box(experiment.reward);
  if (box == nullptr) return;
  const std::vector<std::string> names =
      internal::FindPlantType(experiment.plant.type()).Make(experiment.plant)->state_names();
  const auto index = [&names](const BoxBoundSpec& bound) {
    return std::find(names.begin(), names.end(), bound.state) - names.begin();
  };
  std::stable_sort(box->begin(), box->end(),
                   [&index](const BoxBoundSpec& a, const BoxBoundSpec& b) {
                     return index(a) < index(b);
                   });
}

}  // namespace

Experiment ParseExperiment(const std::string& json_text) {
  Experiment experiment = ReadExperiment(internal::ParseJsonDocument(json_text));
  ValidateExperiment(experiment);
  SortBox(experiment);
  return experiment;
}

void SetSectionType(Experiment& experiment, const std::string& section, const std::string& type) {
  if (section != "plant" && section != "policy" && section != "reward" &&
      section != "algorithm") {
    throw ExperimentError(section, "not a section with a type (plant, policy, reward, algorithm)");
  }
  Json document = internal::ParseJsonDocument(ExperimentToJson(experiment));
  document[section] = {{"type", type}};
  experiment = ReadExperiment(document);
}

Experiment DefaultExperiment() { return ParseExperiment(R"({"plant": {"type": "cart_pole"}})"); }

Experiment LoadExperimentFile(const std::string& path) {
  const auto fail = [&path](const std::string& reason) {
    throw ExperimentError("", "cannot read experiment file '" + path + "': " + reason);
  };
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) fail("it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(errno != 0 ? std::strerror(errno) : "cannot open it");
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) fail("larger than 16 MiB, not an experiment file");
  }
  if (in.bad()) fail("read error");
  return ParseExperiment(text);
}

}  // namespace bps
