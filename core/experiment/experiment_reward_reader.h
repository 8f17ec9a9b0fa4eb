#pragma once
/// Internal to the experiment layer: the "reward" object of an experiment file.

#include "experiment/experiment.h"
#include "experiment/json_document.h"

namespace bps::internal {

/// Reads the reward (an object; {} takes every default) for `plant`: the cart-pole has
/// defaults for every key (SPEC.md 5), the linear-Gaussian plant needs Q and C (quadratic),
/// the weights (absolute) and a box (interval, bounded_quadratic). Throws ExperimentError.
RewardSpec ReadReward(const Json& json, const PlantSpec& plant);

}  // namespace bps::internal
