#pragma once
/// The linear Gaussian policy in an experiment file (SPEC.md 2, eq. 5.11): "policy": {"type":
/// "linear_gaussian", "sigma"}, a ~ N(K s, sigma^2 I) with theta = K row by row; d = ds * da.
/// sigma defaults to 2 (variance 4, thesis 5.2).

namespace bps {

class PolicyType;
const PolicyType& LinearGaussianPolicyType();

/// The policy's own parameters.
struct LinearGaussianPolicySpec {
  double sigma = 2.0;  ///< exploration noise sd in the action's unit (N for the cart-pole)
};

}  // namespace bps
