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

inline const std::vector<std::string> kPlantTypes = {"cart_pole", "linear_gaussian",
                                                     "pantograph"};
inline const std::vector<std::string> kPolicyTypes = {"linear_gaussian", "fuzzy_pd",
                                                      "task_space_pd"};
inline const std::vector<std::string> kRewardTypes = {"interval", "absolute", "quadratic",
                                                      "bounded_quadratic"};
inline const std::vector<std::string> kAlgorithmTypes = {"pmmh", "reinforce", "gpomdp", "enac",
                                                         "adaptive_pd"};
inline const std::vector<std::string> kResamplingNames = {"multinomial", "systematic",
                                                          "stratified", "residual"};
inline const std::vector<std::string> kBaselineNames = {"optimal", "none"};

/// The keys of each policy type and algorithm family; any other key is an error.
inline const std::vector<std::string> kLinearPolicyKeys = {"type", "sigma"};
inline const std::vector<std::string> kFuzzyPolicyKeys = {
    "type", "sigma", "error_state", "rate_state", "error_universe", "rate_universe",
    "consequent"};
inline const std::vector<std::string> kPmmhKeys = {
    "type", "iterations", "particles", "resampling", "ess_threshold", "proposal_cov",
    "prior_mean", "prior_cov", "initial_theta"};
inline const std::vector<std::string> kGradientKeys = {
    "type", "iterations", "episodes", "learning_rate", "eps", "baseline", "initial_theta"};
inline const std::vector<std::string> kAdaptivePdKeys = {
    "type", "iterations", "eta", "error_unit", "epsilon", "delta", "gain_floor",
    "initial_theta"};
/// The task-space PD policy's keys (its error states are the plant's e_x, e_y, e_x_dot,
/// e_y_dot, found by name).
inline const std::vector<std::string> kTaskSpacePdPolicyKeys = {"type", "sigma"};
/// The state names a task_space_pd policy reads, in the order of TaskSpacePdParameters.
inline const std::vector<std::string> kTaskSpaceErrorStates = {"e_x", "e_y", "e_x_dot",
                                                               "e_y_dot"};

/// A CartPoleParameters field and its JSON key (the field's name), for reading and writing.
struct CartPoleField {
  const char* key;
  double CartPoleParameters::*member;
};
/// Every field of CartPoleParameters, in declaration order.
const std::vector<CartPoleField>& CartPoleFields();

/// A numeric PantographParameters field and its JSON key: a member of the parameters or of
/// their geometry (exactly one of the two pointers is set). Keys are the field names, the
/// geometry's l1, l2, l3, l4 and base flattened into the plant object.
struct PantographField {
  const char* key;
  double PantographParameters::*member = nullptr;
  double FiveBarGeometry::*geometry_member = nullptr;

  double& Of(PantographParameters& p) const {
    return member != nullptr ? p.*member : p.geometry.*geometry_member;
  }
  double Of(const PantographParameters& p) const {
    return member != nullptr ? p.*member : p.geometry.*geometry_member;
  }
};
/// Every numeric field of PantographParameters, in declaration order; control_law is the
/// string key "control_law" ("computed_torque" | "plain_pd").
const std::vector<PantographField>& PantographFields();
inline const std::vector<std::string> kControlLawNames = {"computed_torque", "plain_pd"};
std::string ControlLawName(PantographControlLaw law);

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
/// Prior N(0, 1000 I) of thesis 5.2, used for every plant and policy: weakly informative for
/// gains of order 10-100 (and for the fuzzy controller's k_e, k_d of order 1-10).
inline constexpr double kDefaultPriorVariance = 1000.0;

/// Policy-gradient defaults: thesis 5.2's 500 iterations x 100 episodes, the optimal baseline,
/// and, when a file gives neither learning_rate nor eps, the normalised step
/// alpha = sqrt(eps / g^T g) with eps = 0.1: theta moves sqrt(0.1) = 0.32 per iteration
/// whatever the gradient's scale (which differs by orders of magnitude between rewards and
/// methods). 0.1 is what the thesis presets use where a method learns (GPOMDP on the cart-pole
/// with the interval reward learned with 0.01-10; on the fuzzy controller 0.1 was the most
/// reliable); parameters of another scale want another eps.
inline constexpr int kDefaultGradientIterations = 500;
inline constexpr int kDefaultEpisodes = 100;
inline constexpr double kDefaultEps = 0.1;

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
/// Sigma_q = diag(1, 0.1) for the fuzzy controller's (k_e, k_d) on the cart-pole (see the .cpp).
Eigen::MatrixXd FuzzyProposalCov();

}  // namespace bps::internal
