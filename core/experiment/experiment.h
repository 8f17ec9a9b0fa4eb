#pragma once
/// The experiment file: everything a run needs (plant, policy, reward, horizon, gamma, kappa,
/// algorithm, seed), read from and written to JSON. The command line, the tests and (later) the
/// GUI forms are all views of these structs.
///
/// JSON keys (all SI units; for the cart-pole and the pantograph every plant key but "type" has
/// a default):
///   {"name": "...", "description": "...", "groups": ["thesis-5.2-quadratic", ...],
///    "reference": {"figure", "value" or "note", "unit", "source"} (optional, ReferenceFigure),
///    "plant": {"type": "cart_pole", ...CartPoleParameters by field name...}
///           | {"type": "linear_gaussian", "A", "B", "W", "m0", "S0", "dt"}
///           | {"type": "pantograph", "l1", "l2", "l3", "l4", "base" (the geometry),
///              ...every other numeric PantographParameters field by name (masses, inertia,
///              friction, torque_limit, workspace_*, reference_*, singularity_margin, dt,
///              model_mass_scale, model_friction_scale)..., "control_law": "computed_torque" |
///              "plain_pd"},
///    "policy": {"type": "linear_gaussian", "sigma"}
///            | {"type": "fuzzy_pd", "sigma", "error_state", "rate_state", "error_universe",
///               "rate_universe", "consequent"}
///            | {"type": "task_space_pd", "sigma"},
///    "reward": {"type": "interval", "box", "outside"}
///            | {"type": "absolute", "state_weights", "action_weights", "box", "failure"}
///            | {"type": "quadratic", "Q", "C", "failure"}
///            | {"type": "bounded_quadratic", "Q", "C", "box", "failure"},
///    "horizon", "gamma", "kappa", "seed",
///    "algorithm": {"type": "pmmh", "iterations", "particles", "resampling", "ess_threshold",
///                  "proposal_cov", "prior_mean", "prior_cov", "initial_theta"}
///               | {"type": "reinforce" | "gpomdp" | "enac", "iterations", "episodes",
///                  "learning_rate" or "eps", "baseline", "initial_theta"}
///               | {"type": "adaptive_pd", "iterations", "eta", "error_unit", "epsilon",
///                  "delta", "gain_floor", "initial_theta"}}
/// "box" maps state names to [lower, upper], e.g. {"phi": [-0.2094, 0.2094], "p": [-1.5, 1.5]}.
/// Matrices are arrays of rows; a vector is an array of numbers. Unknown keys are errors at
/// every level, and so are duplicate keys; each plant, policy and algorithm type allows only
/// its own keys ("particles" with "enac" is an error, and so is "episodes" with "pmmh" or
/// "eta" with "pmmh").
///
/// Defaults. Top level: horizon 1000, gamma 0.99, kappa 1, seed 1, name and description "", groups
/// []. policy: type "linear_gaussian", sigma 2 (variance 4, thesis 5.2); fuzzy_pd: error_state
/// "phi", rate_state "phi_dot", error_universe pi/2, rate_universe pi/4, consequent 10 (thesis 5.1,
/// SPEC.md 4). task_space_pd: theta = (kp_x, kp_y, kd_x, kd_y) on the plant's states e_x, e_y,
/// e_x_dot, e_y_dot (the pantograph's), sigma in the action's unit (computed torque: m/s^2).
/// reward: type "quadratic". algorithm: type "pmmh", 5000 iterations, 1 particle,
/// multinomial resampling, ess_threshold 1, prior N(0, 1000 I), initial_theta 0 (d = state_dim *
/// action_dim for the linear policy, 2 for fuzzy_pd, 4 for task_space_pd). Gradient types: 500
/// iterations, 100 episodes
/// (thesis 5.2), baseline "optimal" (eNAC accepts and ignores it: its v plays the baseline's role),
/// initial_theta 0, and the step: "learning_rate" gives the fixed step theta += alpha g, "eps" the
/// normalised step alpha = sqrt(eps / g^T g) (theta moves sqrt(eps) per iteration); give at most
/// one; with neither the step is normalised with eps = 0.1 (the presets' choice, see presets.h).
/// adaptive_pd (thesis Alg. 9, algorithms/adaptive_pd.h; needs a task_space_pd policy):
/// "iterations" is the limit on runs (default 200), eta 0.001 per time step with the error in
/// error_unit = 1e-4 m (0.1 mm; the header says why), epsilon 1e-4 (mm^2 s, on J = 1/2 sum
/// |e|^2 dt) and delta 1e-3 (mm, on the mean |e|) for the stopping rules, gain_floor 0,
/// initial_theta 0 (each >= gain_floor).
/// For the cart-pole (SPEC.md 3.1, 5; thesis 5.2): CartPoleParameters' values; Q = diag(12, 1.25,
/// 2, 0.25), C = [[0.01]], failure -1e8 (quadratic, bounded_quadratic); box |phi| <= 12 deg and |p|
/// <= 1.5 m (interval, bounded_quadratic), |phi| <= 12 deg (absolute); outside -10 (interval);
/// state_weights (3, 0.85, 0, 0), action_weights (0.1), failure -1000 (absolute); proposal_cov
/// diag(10, 1, 1, 1), or diag(1, 0.1) for the fuzzy_pd policy's (k_e, k_d). The pantograph's
/// plant keys default to PantographParameters' values (plants/pantograph.h); like the
/// linear-Gaussian plant it has no reward or proposal defaults. The linear-Gaussian
/// plant has no physical defaults: A, B, W, m0, S0 are required (dt defaults to 1), and so are the
/// reward's Q and C, weights and box where its type uses them, and algorithm.proposal_cov. Its
/// states are named "s1", "s2", ...; a fuzzy_pd policy on it must name its error_state and
/// rate_state.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/adaptive_pd.h"
#include "filters/particle_filter.h"
#include "gradients/policy_gradient.h"
#include "plants/cart_pole.h"
#include "plants/linear_gaussian.h"
#include "plants/pantograph.h"
#include "rollout/episode.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

/// A bad experiment: `field` is the JSON path ("algorithm.proposal_cov", "reward.Q[1][0]"),
/// what() is the whole message, "algorithm.proposal_cov: expected a 4x4 matrix, got 3x4".
class ExperimentError : public std::runtime_error {
 public:
  ExperimentError(const std::string& field, const std::string& problem)
      : std::runtime_error(field.empty() ? problem : field + ": " + problem), field_(field) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

struct PlantSpec {
  std::string type = "cart_pole";  ///< "cart_pole" | "linear_gaussian" | "pantograph"
  CartPoleParameters cart_pole;
  LinearGaussianParameters linear_gaussian;
  PantographParameters pantograph;
};

struct PolicySpec {
  std::string type = "linear_gaussian";  ///< "linear_gaussian" | "fuzzy_pd" | "task_space_pd"
  /// Exploration noise sd in the action's unit (N for the cart-pole, variance 4 in thesis 5.2;
  /// m/s^2 or N for the pantograph's task_space_pd, by its control law).
  double sigma = 2.0;
  /// fuzzy_pd only (FuzzyPdParameters): the state names whose negatives are e and e_dot (names
  /// of the plant's states), and the universes E, D (> 0) and consequent magnitude (> 0).
  /// Defaults: "phi", "phi_dot", pi/2, pi/4, 10. The plant must have one action.
  std::string error_state = "phi";
  std::string rate_state = "phi_dot";
  double error_universe = 1.5707963267948966;
  double rate_universe = 0.7853981633974483;
  double consequent = 10.0;
};

struct BoxBoundSpec {
  std::string state;  ///< a state name of the plant, e.g. "phi"
  double lower = 0.0;
  double upper = 0.0;
};

struct RewardSpec {
  std::string type = "quadratic";  ///< "interval" | "absolute" | "quadratic" | "bounded_quadratic"
  Eigen::MatrixXd Q;               ///< quadratic: ds x ds
  Eigen::MatrixXd C;               ///< quadratic: da x da
  std::vector<double> state_weights;   ///< absolute: one per state
  std::vector<double> action_weights;  ///< absolute: one per action
  std::vector<BoxBoundSpec> box;       ///< interval, absolute, bounded_quadratic
  double outside = -10.0;              ///< interval: reward outside the box
  double failure = -1e8;               ///< absolute (-1000 default), (bounded) quadratic
};

/// The algorithm and its options. Only the options of the type's family are read, written and
/// validated; ParseExperiment fills the other family with its defaults (where the plant has
/// them), so that code switching the type gets a usable experiment.
struct AlgorithmSpec {
  std::string type = "pmmh";  ///< "pmmh" | "reinforce" | "gpomdp" | "enac" | "adaptive_pd"
  MetropolisHastingsOptions mh;    ///< pmmh
  ParticleFilterOptions filter;    ///< pmmh
  /// reinforce, gpomdp, enac. The type decides the method: ParseExperiment sets
  /// gradient.method from it and MakePolicyGradient overrides a stale one. step_rule is
  /// kFixed when the file gives "learning_rate", kNormalised otherwise.
  PolicyGradientOptions gradient;
  AdaptivePdOptions adaptive_pd;  ///< adaptive_pd
  bool is_pmmh() const { return type == "pmmh"; }
  /// A policy-gradient method (reinforce, gpomdp, enac); not adaptive_pd.
  bool is_gradient() const { return type == "reinforce" || type == "gpomdp" || type == "enac"; }
  bool is_adaptive_pd() const { return type == "adaptive_pd"; }
  /// The iteration count of the type's own options (PMMH proposals, gradient batches,
  /// adaptive-PD runs at most); what `--iterations` and the GUI's override change.
  int iterations() const {
    if (is_gradient()) return gradient.iterations;
    if (is_adaptive_pd()) return adaptive_pd.max_iterations;
    return mh.iterations;
  }
  void set_iterations(int count) {
    if (is_gradient()) {
      gradient.iterations = count;
    } else if (is_adaptive_pd()) {
      adaptive_pd.max_iterations = count;
    } else {
      mh.iterations = count;
    }
  }
};

/// A figure the literature reports for this experiment, shown beside the measured one (e.g.
/// thesis table 5.3: MCMC's IAE 1256.1 with the interval reward). JSON key "reference", optional:
///   {"figure": "IAE phi+p+a (sum over steps)", "value": 1256.1, "unit": "",
///    "source": "thesis table 5.3"}
/// or, where the source reports no number, "note" instead of "value" ({"figure": ...,
/// "note": "did not converge", "unit": "", "source": ...}). figure and source are non-empty;
/// exactly one of value (finite) and note (non-empty) is given.
struct ReferenceFigure {
  std::string figure;           ///< what was measured, e.g. "IAE phi+p+a (sum over steps)"
  std::optional<double> value;  ///< the reported number, in `unit`
  std::string unit;             ///< "" when the source gives none, e.g. "mm"
  std::string note;             ///< instead of a value: "did not converge"
  std::string source;           ///< "thesis table 5.3"
};

struct Experiment {
  std::string name;
  std::string description;
  PlantSpec plant;
  PolicySpec policy;
  RewardSpec reward;
  int horizon = 1000;   ///< n, steps per episode, >= 1
  double gamma = 0.99;  ///< discount, in (0, 1]
  /// Inverse temperature of the pseudo-posterior mu(theta) E[exp(kappa R)], > 0 (SPEC.md 2).
  /// With returns of order -1e3 per episode, kappa = 1 makes the target so peaked that a
  /// random-walk chain rarely moves; the default preset tempers it with kappa = 0.05.
  double kappa = 1.0;
  std::uint64_t seed = 1;  ///< seeds the sampler's generator: same seed, same chain
  AlgorithmSpec algorithm;
  /// Comparison groups this experiment belongs to (`bps compare GROUP` runs every preset of a
  /// group), e.g. ["thesis-5.2-quadratic"]. JSON key "groups", default empty. Each name is
  /// non-empty, listed once, and made of letters, digits, '-', '_' and '.' (it names a
  /// directory of `bps compare`'s output).
  std::vector<std::string> groups;
  /// The literature's figure for this experiment, if it has one (JSON key "reference").
  std::optional<ReferenceFigure> reference;
};

/// Checks an experiment however it was made (a file, a GUI form, code): known types, sizes
/// against the plant's dimensions (d = the policy's parameter count for the algorithm's
/// vectors), ranges, finiteness, symmetry and definiteness (Q, C, W, S0 positive
/// semi-definite; proposal_cov, prior_cov positive definite), box and fuzzy_pd state names,
/// group names. Throws ExperimentError with the
/// JSON path of the first bad field. ParseExperiment and ExperimentModel call it; call it after
/// changing a parsed experiment (e.g. a command-line override).
void ValidateExperiment(const Experiment& experiment);

/// Parses and fully validates an experiment (sizes, ranges, positive definiteness, NaN, unknown
/// keys and types); fills plant-specific defaults (e.g. the cart-pole's Q, C and boxes, the
/// initial theta 0). Throws ExperimentError naming the field; a syntax error has field "" and
/// the message "malformed JSON at line L, column C: ...". Box bounds come back in the plant's
/// state order. Integers may be written as integral numbers (5e4).
Experiment ParseExperiment(const std::string& json_text);
/// Reads and parses a file; a missing or unreadable file is an ExperimentError too, with field
/// "" and the message "cannot read experiment file 'PATH': REASON".
Experiment LoadExperimentFile(const std::string& path);
/// The experiment as a complete JSON document (every default written out), pretty-printed.
/// ParseExperiment(ExperimentToJson(e)) gives e back.
std::string ExperimentToJson(const Experiment& experiment);

/// The immutable plant, policy and reward of an experiment, built once and shared.
class ExperimentModel {
 public:
  /// Validates (ValidateExperiment, so it throws ExperimentError) and builds the models.
  explicit ExperimentModel(const Experiment& experiment);
  ~ExperimentModel();
  ExperimentModel(const ExperimentModel&) = delete;
  ExperimentModel& operator=(const ExperimentModel&) = delete;

  const Plant& plant() const { return *plant_; }
  const Policy& policy() const { return *policy_; }
  const Reward& reward() const { return *reward_; }
  EpisodeModel episode() const;
  /// The same model with noise-free actions is SimulateOptions::noise_free; this is the kappa,
  /// gamma, horizon of the experiment.
  const Experiment& experiment() const { return experiment_; }

 private:
  Experiment experiment_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Policy> policy_;
  std::unique_ptr<Reward> reward_;
};

/// Parses a comma-separated theta ("73.8,15.8,10.9,12.7") of `dimension` numbers; throws
/// ExperimentError("--theta", ...) when malformed, the wrong length or not finite.
Eigen::VectorXd ParseTheta(const std::string& text, int dimension);

}  // namespace bps
