#pragma once
/// Builds the policy-gradient learner an experiment asks for ("algorithm": {"type":
/// "reinforce" | "gpomdp" | "enac", ...}): thesis Alg. 1-3 on the experiment's model, one batch
/// of `episodes` rollouts per Step().

#include <cstdint>
#include <memory>
#include <optional>

#include "experiment/experiment.h"
#include "gradients/policy_gradient.h"

namespace bps {

/// The returned learner keeps a reference to `model`'s plant, policy and reward, so `model`
/// must outlive it. The method follows algorithm.type (whatever algorithm.gradient.method
/// says). Uses experiment.seed unless `seed_override` is given. Throws ExperimentError
/// ("algorithm.type", ...) when the experiment's algorithm is not a gradient method.
std::unique_ptr<PolicyGradient> MakePolicyGradient(const ExperimentModel& model,
                                                   std::optional<std::uint64_t> seed_override = {});

}  // namespace bps
