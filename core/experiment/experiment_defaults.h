#pragma once
/// Internal to the experiment layer: the defaults an experiment file may leave out, and the
/// names of the known types. Cart-pole values are the thesis' 5.2 settings (SPEC.md 3.1, 5, 6);
/// the linear-Gaussian plant has no physical defaults, so its Q, C, boxes, weights and proposal
/// covariance must be given.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/experiment.h"

namespace bps::internal {

inline const std::vector<std::string> kPlantTypes = {"cart_pole", "linear_gaussian"};
inline const std::vector<std::string> kPolicyTypes = {"linear_gaussian"};
inline const std::vector<std::string> kRewardTypes = {"interval", "absolute", "quadratic",
                                                      "bounded_quadratic"};
inline const std::vector<std::string> kAlgorithmTypes = {"pmmh"};
inline const std::vector<std::string> kResamplingNames = {"multinomial", "systematic",
                                                          "stratified", "residual"};

/// A CartPoleParameters field and its JSON key (the field's name), for reading and writing.
struct CartPoleField {
  const char* key;
  double CartPoleParameters::*member;
};
/// Every field of CartPoleParameters, in declaration order.
const std::vector<CartPoleField>& CartPoleFields();

/// Throws (path, "unknown WHAT type 'foo' (known: a, b)") unless `type` is in `known`.
void CheckKnownType(const std::string& type, const std::vector<std::string>& known,
                    const std::string& what, const std::string& path);

/// The cart-pole's allowed pole angle, 12 deg in rad (SPEC.md 5, thesis 5.2).
inline constexpr double kCartPoleAngleLimit = 12.0 * 3.14159265358979323846 / 180.0;
/// The cart-pole's allowed cart position (m), SPEC.md 5.
inline constexpr double kCartPolePositionLimit = 1.5;

inline constexpr double kDefaultIntervalOutside = -10.0;    // SPEC.md 5
inline constexpr double kDefaultAbsoluteFailure = -1000.0;  // SPEC.md 5
inline constexpr double kDefaultQuadraticFailure = -1e8;    // SPEC.md 5, eq. (5.18)

inline constexpr int kDefaultIterations = 5000;
/// One particle: the thesis' PMMH setting for the cart-pole (5.2) and the hardware (Alg. 11).
inline constexpr int kDefaultParticles = 1;
/// Prior N(0, 1000 I) of thesis 5.2, used for every plant: weakly informative for gains of
/// order 10-100.
inline constexpr double kDefaultPriorVariance = 1000.0;

/// Q = diag(12, 1.25, 2, 0.25), eq. (5.13) with the 5.2 weights.
Eigen::MatrixXd CartPoleQ();
/// C = [[0.01]].
Eigen::MatrixXd CartPoleC();
/// |phi| <= 12 deg and |p| <= 1.5 m: the interval reward's region, also the bounded
/// quadratic's default.
std::vector<BoxBoundSpec> CartPoleRegionBox();
/// |phi| <= 12 deg only: the absolute reward's default region (see the .cpp).
std::vector<BoxBoundSpec> CartPoleAbsoluteBox();
/// (3, 0.85, 0, 0) on (phi, phi_dot, p, p_dot), eq. (5.9).
std::vector<double> CartPoleStateWeights();
/// (0.1) on the force, eq. (5.9).
std::vector<double> CartPoleActionWeights();
/// Sigma_q = diag(10, 1, 1, 1) of thesis 5.2.
Eigen::MatrixXd CartPoleProposalCov();

}  // namespace bps::internal
