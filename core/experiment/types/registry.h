#pragma once
/// Internal to the experiment layer: the tables of known types, one per kind, and their
/// lookups. Adding a type is one line in its kind's table in registry.cpp (and its descriptor's
/// file pair); an unknown name's error lists the known ones.

#include <string>
#include <vector>

#include "experiment/types/descriptors.h"

namespace bps::internal {

const std::vector<const PlantType*>& PlantTypes();
const std::vector<const PolicyType*>& PolicyTypes();
const std::vector<const RewardType*>& RewardTypes();
const std::vector<const AlgorithmType*>& AlgorithmTypes();

/// The descriptor named `name`; throws ExperimentError(path, "unknown plant type 'x' (known:
/// cart_pole, linear_gaussian, pantograph)").
const PlantType& FindPlantType(const std::string& name, const std::string& path = "plant.type");
const PolicyType& FindPolicyType(const std::string& name,
                                 const std::string& path = "policy.type");
const RewardType& FindRewardType(const std::string& name,
                                 const std::string& path = "reward.type");
const AlgorithmType& FindAlgorithmType(const std::string& name,
                                       const std::string& path = "algorithm.type");

/// The names of a kind's types in table order, for messages and the schema.
template <class Descriptor>
std::vector<std::string> NamesOf(const std::vector<const Descriptor*>& types) {
  std::vector<std::string> names;
  for (const Descriptor* type : types) names.push_back(type->name());
  return names;
}

/// Throws (path, "unknown WHAT 'foo' (known: a, b)") unless `name` is in `known`.
void CheckKnownName(const std::string& name, const std::vector<std::string>& known,
                    const std::string& what, const std::string& path);

}  // namespace bps::internal
