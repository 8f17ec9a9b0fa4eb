#pragma once
/// Internal to the experiment layer: reading, writing, checking and building a reward's box
/// (box_spec.h), for the reward types that have one.

#include <string>
#include <vector>

#include "experiment/json/json_fields.h"
#include "experiment/types/rewards/box_spec.h"
#include "rewards/state_box.h"

namespace bps::internal {

/// {"phi": [-0.2, 0.2], ...} in file order (ParseExperiment sorts it by state later).
std::vector<BoxBoundSpec> ReadBox(const Json& json, const std::string& path);
Json BoxToJson(const std::vector<BoxBoundSpec>& box);
/// Known states, each bounded once, lower < upper, finite; `required` asks for a bound at all
/// (the message names `reward_type`: "an interval reward needs at least one bound").
void CheckBox(const std::vector<BoxBoundSpec>& box, bool required, const Plant& plant,
              const std::string& reward_type);
/// The box with state names mapped to the plant's indices.
StateBox MakeStateBox(const std::vector<BoxBoundSpec>& box, const Plant& plant);

/// The index of state `name` in `plant`'s state names, or -1.
int StateIndex(const Plant& plant, const std::string& name);
/// Throws (path, "unknown state 'x' (states: phi, phi_dot, p, p_dot)") unless `plant` has it.
void CheckStateName(const std::string& name, const Plant& plant, const std::string& path);

}  // namespace bps::internal

namespace bps {
class PlantType;
}  // namespace bps

namespace bps::internal {

/// The value of `key`, or nullptr when absent and `has_default`; when absent without a default
/// throws (reward.KEY, "required for a linear_gaussian plant (no default)").
const Json* FindOrRequire(const ObjectFields& fields, const std::string& key, bool has_default,
                          const PlantType& plant);

}  // namespace bps::internal
