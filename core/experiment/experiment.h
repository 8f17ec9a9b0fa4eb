#pragma once
/// The experiment file: everything a run needs (plant, policy, reward, horizon, gamma, kappa,
/// algorithm, seed), read from and written to JSON. The command line, the tests and (later) the
/// GUI forms are all views of these structs.
///
/// JSON keys (all SI units; every key but "plant.type" has a default):
///   {"name": "...", "description": "...",
///    "plant": {"type": "cart_pole", ...CartPoleParameters by field name...}
///           | {"type": "linear_gaussian", "A", "B", "W", "m0", "S0", "dt"},
///    "policy": {"type": "linear_gaussian", "sigma"},
///    "reward": {"type": "interval", "box", "outside"}
///            | {"type": "absolute", "state_weights", "action_weights", "box", "failure"}
///            | {"type": "quadratic", "Q", "C", "failure"}
///            | {"type": "bounded_quadratic", "Q", "C", "box", "failure"},
///    "horizon", "gamma", "kappa", "seed",
///    "algorithm": {"type": "pmmh", "iterations", "particles", "resampling", "ess_threshold",
///                  "proposal_cov", "prior_mean", "prior_cov", "initial_theta"}}
/// "box" maps state names to [lower, upper], e.g. {"phi": [-0.2094, 0.2094], "p": [-1.5, 1.5]}.
/// Matrices are arrays of rows; a vector is an array of numbers.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "filters/particle_filter.h"
#include "plants/cart_pole.h"
#include "plants/linear_gaussian.h"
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
  std::string type = "cart_pole";  ///< "cart_pole" | "linear_gaussian"
  CartPoleParameters cart_pole;
  LinearGaussianParameters linear_gaussian;
};

struct PolicySpec {
  std::string type = "linear_gaussian";
  double sigma = 2.0;  ///< exploration noise sd (N for the cart-pole; variance 4 in thesis 5.2)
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

struct AlgorithmSpec {
  std::string type = "pmmh";
  MetropolisHastingsOptions mh;
  ParticleFilterOptions filter;
};

struct Experiment {
  std::string name;
  std::string description;
  PlantSpec plant;
  PolicySpec policy;
  RewardSpec reward;
  int horizon = 1000;
  double gamma = 0.99;
  double kappa = 1.0;
  std::uint64_t seed = 1;
  AlgorithmSpec algorithm;
};

/// Checks an experiment however it was made (a file, a GUI form, code): known types, sizes
/// against the plant's dimensions (d = state_dim * action_dim for the algorithm's vectors),
/// ranges, finiteness, symmetry and definiteness (Q, C, W, S0 positive semi-definite;
/// proposal_cov, prior_cov positive definite), box state names. Throws ExperimentError with the
/// JSON path of the first bad field. ParseExperiment and ExperimentModel call it; call it after
/// changing a parsed experiment (e.g. a command-line override).
void ValidateExperiment(const Experiment& experiment);

/// Parses and fully validates an experiment (sizes, ranges, positive definiteness, NaN, unknown
/// keys and types); fills plant-specific defaults (e.g. the cart-pole's Q, C and boxes, the
/// initial theta 0). Throws ExperimentError naming the field.
Experiment ParseExperiment(const std::string& json_text);
/// Reads and parses a file; a missing or unreadable file is an ExperimentError too.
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
