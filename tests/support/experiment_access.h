#pragma once
// The tests' view of an experiment's typed sections: each accessor returns the parameters of
// the section's type (a std::logic_error from TypeSpec::As when the experiment has another
// type, which fails the test that guessed wrong). A temporary experiment (a preset parsed in
// the same expression) works too: the reference lives as long as the full expression.

#include <stdexcept>
#include <vector>

#include "algorithms/adaptive_pd.h"
#include "experiment/experiment.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "experiment/types/policies/fuzzy_pd_policy_type.h"
#include "experiment/types/policies/linear_gaussian_policy_type.h"
#include "experiment/types/policies/task_space_pd_policy_type.h"
#include "experiment/types/rewards/absolute_reward_type.h"
#include "experiment/types/rewards/interval_reward_type.h"
#include "experiment/types/rewards/quadratic_reward_type.h"
#include "gradients/policy_gradient.h"
#include "plants/cart_pole.h"
#include "plants/linear_gaussian.h"
#include "plants/pantograph/pantograph.h"

namespace bps::testing {

template <class E>
auto& PmmhOf(E&& e) { return e.algorithm.template As<PmmhSpec>(); }
template <class E>
auto& GradientOf(E&& e) { return e.algorithm.template As<PolicyGradientOptions>(); }
template <class E>
auto& AdaptivePdOf(E&& e) { return e.algorithm.template As<AdaptivePdOptions>(); }
template <class E>
auto& CartPoleOf(E&& e) { return e.plant.template As<CartPoleParameters>(); }
template <class E>
auto& LinearGaussianOf(E&& e) { return e.plant.template As<LinearGaussianParameters>(); }
template <class E>
auto& PantographOf(E&& e) { return e.plant.template As<PantographParameters>(); }
template <class E>
auto& FuzzyOf(E&& e) { return e.policy.template As<FuzzyPdPolicySpec>(); }

/// The exploration noise of whichever policy the experiment has.
template <class E>
auto& SigmaOf(E&& e) {
  if (e.policy.template Holds<FuzzyPdPolicySpec>()) return FuzzyOf(e).sigma;
  if (e.policy.template Holds<TaskSpacePdPolicySpec>()) {
    return e.policy.template As<TaskSpacePdPolicySpec>().sigma;
  }
  return e.policy.template As<LinearGaussianPolicySpec>().sigma;
}

/// Q, C and the failure reward of a quadratic or bounded quadratic reward.
template <class E>
auto& RewardQ(E&& e) {
  if (e.reward.template Holds<BoundedQuadraticRewardSpec>()) {
    return e.reward.template As<BoundedQuadraticRewardSpec>().Q;
  }
  return e.reward.template As<QuadraticRewardSpec>().Q;
}
template <class E>
auto& RewardC(E&& e) {
  if (e.reward.template Holds<BoundedQuadraticRewardSpec>()) {
    return e.reward.template As<BoundedQuadraticRewardSpec>().C;
  }
  return e.reward.template As<QuadraticRewardSpec>().C;
}
template <class E>
auto& RewardFailure(E&& e) {
  if (e.reward.template Holds<BoundedQuadraticRewardSpec>()) {
    return e.reward.template As<BoundedQuadraticRewardSpec>().failure;
  }
  if (e.reward.template Holds<AbsoluteRewardSpec>()) {
    return e.reward.template As<AbsoluteRewardSpec>().failure;
  }
  return e.reward.template As<QuadraticRewardSpec>().failure;
}
template <class E>
auto& AbsoluteOf(E&& e) { return e.reward.template As<AbsoluteRewardSpec>(); }
template <class E>
auto& IntervalOf(E&& e) { return e.reward.template As<IntervalRewardSpec>(); }

/// The reward's box, to read or change; std::logic_error for a reward without one.
template <class E>
auto& BoxOf(E&& e) {
  if (e.reward.template Holds<IntervalRewardSpec>()) return IntervalOf(e).box;
  if (e.reward.template Holds<AbsoluteRewardSpec>()) return AbsoluteOf(e).box;
  if (e.reward.template Holds<BoundedQuadraticRewardSpec>()) {
    return e.reward.template As<BoundedQuadraticRewardSpec>().box;
  }
  throw std::logic_error("the reward '" + e.reward.type() + "' has no box");
}

}  // namespace bps::testing
