// ValidateExperiment: every rule an experiment must satisfy, whoever built it, reported with
// the JSON path of the field (experiment.h lists the keys).
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "experiment/experiment.h"
#include "experiment/experiment_checks.h"
#include "experiment/experiment_defaults.h"
#include "experiment/experiment_factory.h"
#include "experiment/json_document.h"
#include "experiment/json_fields.h"

namespace bps {

namespace {

using internal::CheckAtLeast;
using internal::CheckFinite;
using internal::CheckFiniteNumber;
using internal::CheckKnownType;
using internal::CheckNonNegative;
using internal::CheckPositive;
using internal::CheckSize;
using internal::CheckSymmetricPd;
using internal::CheckSymmetricPsd;
using internal::CheckUnitInterval;
using internal::FormatNumber;
using internal::IndexPath;

void CheckCartPole(const CartPoleParameters& parameters) {
  for (const internal::CartPoleField& field : internal::CartPoleFields()) {
    const std::string path = std::string("plant.") + field.key;
    const double value = parameters.*field.member;
    // Masses, length and step must be positive; friction, gravity and the initial spreads may
    // be zero (a frictionless cart, no gravity, a fixed initial state).
    const bool positive = std::strcmp(field.key, "pole_mass") == 0 ||
                          std::strcmp(field.key, "cart_mass") == 0 ||
                          std::strcmp(field.key, "pole_length") == 0 ||
                          std::strcmp(field.key, "dt") == 0;
    if (positive) {
      CheckPositive(value, path);
    } else {
      CheckNonNegative(value, path);
    }
  }
}

void CheckLinearGaussian(const LinearGaussianParameters& parameters) {
  const Eigen::MatrixXd& A = parameters.A;
  if (A.rows() < 1 || A.rows() != A.cols()) {
    throw ExperimentError("plant.A", "expected a square matrix with at least one row, got " +
                                         std::to_string(A.rows()) + "x" +
                                         std::to_string(A.cols()));
  }
  CheckFinite(A, "plant.A");
  const Eigen::Index ds = A.rows();
  const Eigen::MatrixXd& B = parameters.B;
  if (B.rows() != ds || B.cols() < 1) {
    throw ExperimentError("plant.B", "expected a " + std::to_string(ds) +
                                         "xda matrix (a row per state, da >= 1 columns), got " +
                                         std::to_string(B.rows()) + "x" +
                                         std::to_string(B.cols()));
  }
  CheckFinite(B, "plant.B");
  CheckSize(parameters.W, ds, ds, "plant.W");
  CheckSymmetricPsd(parameters.W, "plant.W");
  CheckSize(parameters.m0, ds, "plant.m0");
  CheckFinite(parameters.m0, "plant.m0");
  CheckSize(parameters.S0, ds, ds, "plant.S0");
  CheckSymmetricPsd(parameters.S0, "plant.S0");
  CheckPositive(parameters.dt, "plant.dt");
}

void CheckPantograph(const PantographParameters& parameters) {
  for (const internal::PantographField& field : internal::PantographFields()) {
    CheckFiniteNumber(field.Of(parameters), std::string("plant.") + field.key);
  }
  if (parameters.control_law != PantographControlLaw::kComputedTorque &&
      parameters.control_law != PantographControlLaw::kPlainPd) {
    throw ExperimentError("plant.control_law", "must be computed_torque or plain_pd");
  }
  std::string error;
  if (parameters.IsValid(&error)) return;
  // IsValid's message starts with the field's name where it names one ("dt: must be > 0").
  std::string path = "plant";
  const std::size_t colon = error.find(':');
  if (colon != std::string::npos) {
    const std::string key = error.substr(0, colon);
    for (const internal::PantographField& field : internal::PantographFields()) {
      if (key == field.key || key == std::string("geometry.") + field.key) {
        path += "." + std::string(field.key);
        error = error.substr(colon + 1);
        if (!error.empty() && error.front() == ' ') error.erase(0, 1);
        break;
      }
    }
  }
  throw ExperimentError(path, error);
}

void CheckPlant(const PlantSpec& plant) {
  CheckKnownType(plant.type, internal::kPlantTypes, "plant type", "plant.type");
  if (plant.type == "cart_pole") {
    CheckCartPole(plant.cart_pole);
  } else if (plant.type == "pantograph") {
    CheckPantograph(plant.pantograph);
  } else {
    CheckLinearGaussian(plant.linear_gaussian);
  }
}

std::string StateList(const Plant& plant) {
  std::string list;
  for (const std::string& name : plant.state_names()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

void CheckStateName(const std::string& name, const Plant& plant, const std::string& path) {
  if (internal::StateIndex(plant, name) < 0) {
    throw ExperimentError(path, "unknown state '" + name + "' (states: " + StateList(plant) + ")");
  }
}

void CheckPolicy(const PolicySpec& policy, const Plant& plant) {
  CheckKnownType(policy.type, internal::kPolicyTypes, "policy type", "policy.type");
  CheckPositive(policy.sigma, "policy.sigma");
  if (policy.type == "task_space_pd") {
    if (plant.action_dim() != 2) {
      throw ExperimentError("policy.type", "a task_space_pd policy drives two actions, but the "
                                           "plant has " + std::to_string(plant.action_dim()));
    }
    for (const std::string& name : internal::kTaskSpaceErrorStates) {
      if (internal::StateIndex(plant, name) < 0) {
        throw ExperimentError("policy.type", "a task_space_pd policy reads the state '" + name +
                                                 "', which the plant lacks (states: " +
                                                 StateList(plant) + ")");
      }
    }
    return;
  }
  if (policy.type != "fuzzy_pd") return;
  if (plant.action_dim() != 1) {
    throw ExperimentError("policy.type", "a fuzzy_pd policy drives one action, but the plant has " +
                                             std::to_string(plant.action_dim()) + " actions");
  }
  CheckStateName(policy.error_state, plant, "policy.error_state");
  CheckStateName(policy.rate_state, plant, "policy.rate_state");
  CheckPositive(policy.error_universe, "policy.error_universe");
  CheckPositive(policy.rate_universe, "policy.rate_universe");
  CheckPositive(policy.consequent, "policy.consequent");
}

void CheckWeights(const std::vector<double>& weights, int size, const std::string& path) {
  if (static_cast<int>(weights.size()) != size) {
    throw ExperimentError(path, "expected " + std::to_string(size) + " numbers, got " +
                                    std::to_string(weights.size()));
  }
  for (std::size_t i = 0; i < weights.size(); ++i) {
    CheckNonNegative(weights[i], IndexPath(path, i));
  }
}

void CheckBox(const std::vector<BoxBoundSpec>& box, bool required, const Plant& plant,
              const std::string& reward_type) {
  const std::string path = "reward.box";
  if (required && box.empty()) {
    const char* article = reward_type.front() == 'i' || reward_type.front() == 'a' ? "an " : "a ";
    throw ExperimentError(path, article + reward_type +
                                    " reward needs at least one bound, e.g. {\"" +
                                    plant.state_names().front() + "\": [-1, 1]}");
  }
  for (std::size_t i = 0; i < box.size(); ++i) {
    const BoxBoundSpec& bound = box[i];
    CheckStateName(bound.state, plant, path);
    for (std::size_t j = 0; j < i; ++j) {
      if (box[j].state == bound.state) {
        throw ExperimentError(path, "state '" + bound.state + "' is bounded twice");
      }
    }
    const std::string bound_path = path + "." + bound.state;
    CheckFiniteNumber(bound.lower, IndexPath(bound_path, 0));
    CheckFiniteNumber(bound.upper, IndexPath(bound_path, 1));
    if (!(bound.lower < bound.upper)) {
      throw ExperimentError(bound_path, "the lower bound " + FormatNumber(bound.lower) +
                                            " must be below the upper bound " +
                                            FormatNumber(bound.upper));
    }
  }
}

void CheckReward(const RewardSpec& reward, const Plant& plant) {
  CheckKnownType(reward.type, internal::kRewardTypes, "reward type", "reward.type");
  const int ds = plant.state_dim();
  const int da = plant.action_dim();
  if (reward.type == "interval") {
    CheckBox(reward.box, true, plant, reward.type);
    CheckFiniteNumber(reward.outside, "reward.outside");
    return;
  }
  if (reward.type == "absolute") {
    CheckWeights(reward.state_weights, ds, "reward.state_weights");
    CheckWeights(reward.action_weights, da, "reward.action_weights");
    CheckBox(reward.box, false, plant, reward.type);
  } else {
    CheckSize(reward.Q, ds, ds, "reward.Q");
    CheckSymmetricPsd(reward.Q, "reward.Q");
    CheckSize(reward.C, da, da, "reward.C");
    CheckSymmetricPsd(reward.C, "reward.C");
    if (reward.type == "quadratic" && !reward.box.empty()) {
      throw ExperimentError("reward.box", "a quadratic reward has no box (use bounded_quadratic)");
    }
    if (reward.type == "bounded_quadratic") CheckBox(reward.box, true, plant, reward.type);
  }
  CheckFiniteNumber(reward.failure, "reward.failure");
}

void CheckPmmh(const AlgorithmSpec& algorithm, int dimension) {
  const MetropolisHastingsOptions& mh = algorithm.mh;
  CheckAtLeast(mh.iterations, 1, "algorithm.iterations");
  CheckAtLeast(algorithm.filter.particles, 1, "algorithm.particles");
  CheckUnitInterval(algorithm.filter.ess_threshold, "algorithm.ess_threshold");
  CheckSize(mh.proposal_cov, dimension, dimension, "algorithm.proposal_cov");
  CheckSymmetricPd(mh.proposal_cov, "algorithm.proposal_cov");
  CheckSize(mh.prior_mean, dimension, "algorithm.prior_mean");
  CheckFinite(mh.prior_mean, "algorithm.prior_mean");
  CheckSize(mh.prior_cov, dimension, dimension, "algorithm.prior_cov");
  CheckSymmetricPd(mh.prior_cov, "algorithm.prior_cov");
  CheckSize(mh.initial_theta, dimension, "algorithm.initial_theta");
  CheckFinite(mh.initial_theta, "algorithm.initial_theta");
  // The options' own checks, as a guard should they learn rules this file does not know.
  std::string error;
  if (!algorithm.filter.IsValid(&error) || !mh.IsValid(&error)) {
    throw ExperimentError("algorithm", error);
  }
}

void CheckGradient(const AlgorithmSpec& algorithm, int dimension) {
  // gradient.method is not checked against the type: the type decides (MakePolicyGradient).
  const PolicyGradientOptions& options = algorithm.gradient;
  CheckAtLeast(options.iterations, 1, "algorithm.iterations");
  CheckAtLeast(options.episodes, 1, "algorithm.episodes");
  if (options.step_rule == StepRule::kFixed) {
    CheckPositive(options.learning_rate, "algorithm.learning_rate");
  } else {
    CheckPositive(options.eps, "algorithm.eps");
  }
  CheckSize(options.initial_theta, dimension, "algorithm.initial_theta");
  CheckFinite(options.initial_theta, "algorithm.initial_theta");
  std::string error;
  PolicyGradientOptions checked = options;
  checked.method = *ParseGradientMethod(algorithm.type);
  if (!checked.IsValid(&error)) throw ExperimentError("algorithm", error);
}

void CheckAdaptivePd(const AlgorithmSpec& algorithm, const PolicySpec& policy, int dimension) {
  if (policy.type != "task_space_pd") {
    throw ExperimentError("algorithm.type", "adaptive_pd adapts the gains of a task_space_pd "
                                            "policy, but the policy is '" + policy.type + "'");
  }
  const AdaptivePdOptions& options = algorithm.adaptive_pd;
  CheckAtLeast(options.max_iterations, 1, "algorithm.iterations");
  CheckPositive(options.eta, "algorithm.eta");
  CheckPositive(options.error_unit, "algorithm.error_unit");
  CheckNonNegative(options.epsilon, "algorithm.epsilon");
  CheckNonNegative(options.delta, "algorithm.delta");
  CheckFiniteNumber(options.gain_floor, "algorithm.gain_floor");
  CheckSize(options.initial_theta, dimension, "algorithm.initial_theta");
  CheckFinite(options.initial_theta, "algorithm.initial_theta");
  for (Eigen::Index k = 0; k < options.initial_theta.size(); ++k) {
    if (options.initial_theta[k] < options.gain_floor) {
      throw ExperimentError(IndexPath("algorithm.initial_theta", static_cast<std::size_t>(k)),
                            "must be >= gain_floor " + FormatNumber(options.gain_floor) +
                                ", got " + FormatNumber(options.initial_theta[k]));
    }
  }
  std::string error;
  if (!options.IsValid(&error)) throw ExperimentError("algorithm", error);
}

void CheckAlgorithm(const AlgorithmSpec& algorithm, const PolicySpec& policy, int dimension) {
  CheckKnownType(algorithm.type, internal::kAlgorithmTypes, "algorithm type", "algorithm.type");
  if (algorithm.is_gradient()) {
    CheckGradient(algorithm, dimension);
  } else if (algorithm.is_adaptive_pd()) {
    CheckAdaptivePd(algorithm, policy, dimension);
  } else {
    CheckPmmh(algorithm, dimension);
  }
}

void CheckGroups(const std::vector<std::string>& groups) {
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string path = IndexPath("groups", i);
    const std::string& group = groups[i];
    // Group names are command-line arguments (`bps compare GROUP`) and directory names.
    if (group.empty()) throw ExperimentError(path, "a group name must not be empty");
    for (const char c : group) {
      const bool allowed = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                           (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
      if (!allowed) {
        throw ExperimentError(path, "group name '" + group +
                                        "' may hold only letters, digits, '-', '_' and '.'");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (groups[j] == group) {
        throw ExperimentError(path, "group '" + group + "' is listed twice");
      }
    }
  }
}

// The reference is shown beside measured figures: it must say what it is and where from.
void CheckReference(const ReferenceFigure& reference) {
  if (reference.figure.empty()) {
    throw ExperimentError("reference.figure", "required: what the reference measures");
  }
  if (reference.source.empty()) {
    throw ExperimentError("reference.source", "required: where the figure is reported");
  }
  if (reference.value.has_value() == !reference.note.empty()) {
    throw ExperimentError("reference", "give exactly one of \"value\" (a number) and "
                                       "\"note\" (a text such as \"did not converge\")");
  }
  if (reference.value) CheckFiniteNumber(*reference.value, "reference.value");
}

}  // namespace

void ValidateExperiment(const Experiment& experiment) {
  CheckPlant(experiment.plant);
  std::unique_ptr<Plant> plant;
  try {
    plant = internal::MakePlant(experiment.plant);
  } catch (const std::invalid_argument& error) {
    // Not expected: CheckPlant is stricter than the plants' own guards.
    throw ExperimentError("plant", error.what());
  }
  CheckGroups(experiment.groups);
  if (experiment.reference) CheckReference(*experiment.reference);
  CheckPolicy(experiment.policy, *plant);
  CheckReward(experiment.reward, *plant);
  CheckAtLeast(experiment.horizon, 1, "horizon");
  CheckUnitInterval(experiment.gamma, "gamma");
  CheckPositive(experiment.kappa, "kappa");
  CheckAlgorithm(experiment.algorithm, experiment.policy,
                 internal::ParameterDim(experiment.plant, experiment.policy));
}

}  // namespace bps
