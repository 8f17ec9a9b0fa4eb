#pragma once
/// The experiment file: everything a run needs (plant, policy, reward, horizon, gamma, kappa,
/// algorithm, seed), read from and written to JSON. The command line, the tests and the GUI
/// forms are all views of these structs.
///
/// JSON keys (all SI units):
///   {"name": "...", "description": "...", "groups": ["thesis-5.2-quadratic", ...],
///    "reference": {"figure", "value" or "note", "unit", "source"} (optional, reference_figure.h),
///    "plant": {"type": ..., the type's keys}, "policy": {"type": ..., ...},
///    "reward": {"type": ..., ...}, "horizon", "gamma", "kappa", "seed",
///    "algorithm": {"type": ..., ...}}
/// Each section's type defines its keys, defaults and rules in one descriptor under
/// experiment/types/ (e.g. types/plants/cart_pole_type.h, types/algorithms/pmmh_type.h, which
/// also declare the parameter structs that PlantSpec::As<P>() and friends return); the section
/// holds only its type's parameters (type_spec.h). "plant.type" is required, every other key
/// has a default where the plant supplies one (the cart-pole's thesis 5.2 task); the policy
/// defaults to "linear_gaussian", the reward to "quadratic", the algorithm to "pmmh".
/// "box" maps state names to [lower, upper], e.g. {"phi": [-0.2094, 0.2094], "p": [-1.5, 1.5]}.
/// Matrices are arrays of rows; a vector is an array of numbers. Unknown keys are errors at
/// every level, and so are duplicate keys; each type allows only its own keys ("particles"
/// with "enac" is an error, and so is "episodes" with "pmmh").
///
/// Defaults at the top level: horizon 1000, gamma 0.99, kappa 1, seed 1, name and description
/// "", groups [].

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/reference_figure.h"
#include "experiment/type_spec.h"
#include "experiment/types/rewards/box_spec.h"
#include "rollout/episode.h"
#include "rollout/episode_source.h"

namespace bps {

class Plant;
class Policy;
class Reward;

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

/// The immutable plant, policy and reward of an experiment, built once and shared, and the
/// source of its episodes: simulated by default, or one a caller supplies (a device over a
/// link runs the episodes on the robot; rollout/episode_source.h).
class ExperimentModel {
 public:
  /// Validates (ValidateExperiment, so it throws ExperimentError) and builds the models.
  /// Episodes are simulated unless `source` is given, which then runs them (it must run this
  /// experiment's policy and horizon).
  explicit ExperimentModel(const Experiment& experiment,
                           std::unique_ptr<EpisodeSource> source = nullptr);
  /// Builds the source after the plant, policy and reward, from them: a device's source
  /// computes returns with this model's reward (link/host/device_episode_source.h). `factory`
  /// is called once, here; it must not return null.
  using SourceFactory = std::function<std::unique_ptr<EpisodeSource>(const ExperimentModel&)>;
  ExperimentModel(const Experiment& experiment, const SourceFactory& factory);
  ~ExperimentModel();
  ExperimentModel(const ExperimentModel&) = delete;
  ExperimentModel& operator=(const ExperimentModel&) = delete;

  const Plant& plant() const { return *plant_; }
  const Policy& policy() const { return *policy_; }
  const Reward& reward() const { return *reward_; }
  EpisodeModel episode() const;
  /// Where the PMMH estimate, the gradient learners and the test run get their episodes. A
  /// device's source keeps link state, so it is not const; one run uses it at a time.
  EpisodeSource& episode_source() const { return *source_; }
  /// The same model with noise-free actions is SimulateOptions::noise_free; this is the kappa,
  /// gamma, horizon of the experiment.
  const Experiment& experiment() const { return experiment_; }

 private:
  Experiment experiment_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Policy> policy_;
  std::unique_ptr<Reward> reward_;
  std::unique_ptr<EpisodeSource> source_;
};

/// Replaces `section` ("plant", "policy", "reward" or "algorithm") by `type` with that type's
/// defaults for the rest of the experiment (the cart-pole's Sigma_q for "pmmh", say); the other
/// sections keep their values. Not validated (a switch may leave, e.g., theta of the wrong
/// length); throws ExperimentError for an unknown section or type, or a type that needs keys
/// the experiment cannot supply ("required for a linear_gaussian plant (no default)").
void SetSectionType(Experiment& experiment, const std::string& section, const std::string& type);

/// The cart-pole of thesis 5.2 with every default: ParseExperiment of {"plant": {"type":
/// "cart_pole"}}.
Experiment DefaultExperiment();

/// What an experiment's algorithm says of itself (its type's descriptor), for progress,
/// command-line overrides and comparisons.
struct AlgorithmFacts {
  std::string table_name;          ///< "samples.csv" (MCMC draws) or "learning.csv"
  int iterations = 0;              ///< what `--iterations` sets (adaptive PD: at most)
  int rollouts_per_iteration = 1;  ///< PMMH its particles, a gradient method its batch
  bool evaluates_initial_state = false;  ///< PMMH also estimates its start (iteration 0)
  /// Rollouts before the first iteration: PMMH N (its initial state), tempered SMC M N (its
  /// initial population), the others 0.
  long long initial_rollouts = 0;
  bool uses_kappa = false;         ///< kappa changes the run (MCMC); a gradient method ignores it
  /// Rollouts the whole run simulates: initial_rollouts + iterations x rollouts per iteration.
  long long planned_rollouts() const {
    return initial_rollouts + static_cast<long long>(iterations) * rollouts_per_iteration;
  }
};
AlgorithmFacts DescribeAlgorithm(const Experiment& experiment);
/// Sets a count of the algorithm's that a user may override on the command line
/// ("particles", "episodes"); false, changing nothing, when the algorithm has no such count.
bool SetAlgorithmCount(Experiment& experiment, const std::string& key, int value);
/// The algorithm types that have the count `key` ("particles": pmmh), or that use kappa, in
/// the registry's order: what a refused command-line option names.
std::vector<std::string> AlgorithmTypesWithCount(const std::string& key);
std::vector<std::string> AlgorithmTypesUsingKappa();
/// Sets a number of the algorithm section by its key ("rho") as a file would say it: the
/// experiment is written, the key set and the file read back, so every check of the type applies
/// (ExperimentError naming "algorithm.rho" when out of range). False, changing nothing, when
/// the algorithm has no such option.
bool SetAlgorithmNumber(Experiment& experiment, const std::string& key, double value);
/// The algorithm types with the option `key` in their section, in the registry's order.
std::vector<std::string> AlgorithmTypesWithOption(const std::string& key);
/// The position of an algorithm type in the registry, the order of the thesis' tables (pmmh,
/// enac, gpomdp, reinforce, adaptive_pd); the number of types for an unknown one.
int AlgorithmOrder(const std::string& type);

/// The reward's box of state bounds (in the plant's state order); empty when its type has none.
std::vector<BoxBoundSpec> RewardBox(const Experiment& experiment);
/// d, the length of theta, for the experiment's plant and policy.
int ParameterDim(const Experiment& experiment);

/// Parses a comma-separated theta ("73.8,15.8,10.9,12.7") of `dimension` numbers; throws
/// ExperimentError("--theta", ...) when malformed, the wrong length or not finite.
Eigen::VectorXd ParseTheta(const std::string& text, int dimension);

}  // namespace bps
