#pragma once
/// The PD-type fuzzy controller of thesis 5.1 in an experiment file (SPEC.md 4): "policy":
/// {"type": "fuzzy_pd", "sigma", "error_state", "rate_state", "error_universe",
/// "rate_universe", "consequent"}; theta = (k_e, k_d), d = 2; the plant must have one action.
/// Defaults: sigma 2, "phi", "phi_dot", pi/2, pi/4, 10. On a plant without those state names
/// (the linear-Gaussian one's are s1, s2, ...) the file must name its states.

#include <string>

namespace bps {

class PolicyType;
const PolicyType& FuzzyPdPolicyType();

/// The policy's own parameters (FuzzyPdParameters by state name rather than index).
struct FuzzyPdPolicySpec {
  double sigma = 2.0;  ///< exploration noise sd on the output, in the action's unit
  std::string error_state = "phi";    ///< the state whose negative is e
  std::string rate_state = "phi_dot"; ///< the state whose negative is e_dot
  double error_universe = 1.5707963267948966;  ///< E > 0, in the error state's unit (pi/2)
  double rate_universe = 0.7853981633974483;   ///< D > 0 (pi/4)
  double consequent = 10.0;                    ///< C > 0, in the action's unit
};

}  // namespace bps
