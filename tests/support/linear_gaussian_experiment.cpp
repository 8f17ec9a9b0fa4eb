#include "support/linear_gaussian_experiment.h"

#include <utility>

#include <nlohmann/json.hpp>

#include "support/experiment_access.h"

namespace bps::testing {

Experiment TwoGainExperiment(const std::string& name, std::uint64_t seed,
                             const std::string& algorithm) {
  nlohmann::json document = nlohmann::json::parse(R"({
    "plant": {"type": "linear_gaussian",
              "A": [[1.0, 0.2], [0.0, 0.9]], "B": [[0.25], [0.5]],
              "W": [[0.01, 0.0], [0.0, 0.01]], "m0": [1.0, 1.0],
              "S0": [[0.25, 0.0], [0.0, 0.25]], "dt": 1.0},
    "policy": {"type": "linear_gaussian", "sigma": 0.3},
    "reward": {"type": "quadratic", "Q": [[1.0, 0.0], [0.0, 0.5]], "C": [[0.1]]},
    "horizon": 10, "gamma": 1.0, "kappa": 0.5,
    "algorithm": {"type": "pmmh",
                  "prior_mean": [0.0, 0.0], "prior_cov": [[1.0, 0.0], [0.0, 1.0]],
                  "initial_theta": [0.0, 0.0]}
  })");
  document["name"] = name;
  document["seed"] = seed;
  document["algorithm"].merge_patch(nlohmann::json::parse(algorithm));
  return ParseExperiment(document.dump());
}

LinearGaussianProblem ProblemOf(const Experiment& experiment) {
  const LinearGaussianParameters& plant = LinearGaussianOf(experiment);
  LinearGaussianProblem problem;
  problem.A = plant.A;
  problem.B = plant.B;
  problem.W = plant.W;
  problem.m0 = plant.m0;
  problem.S0 = plant.S0;
  problem.K = Eigen::MatrixXd::Zero(plant.B.cols(), plant.A.rows());
  problem.sigma = experiment.policy.As<LinearGaussianPolicySpec>().sigma;
  problem.Q = experiment.reward.As<QuadraticRewardSpec>().Q;
  problem.C = experiment.reward.As<QuadraticRewardSpec>().C;
  problem.horizon = experiment.horizon;
  problem.gamma = experiment.gamma;
  problem.kappa = experiment.kappa;
  return problem;
}

EpisodeOutcome ExactLogJSource::DoRun(const double* theta, const EpisodeRequest&, Rng&,
                                      Trajectory*) {
  // theta is K row-major (LinearGaussianProblem::theta).
  const Eigen::MatrixXd K = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                                                          Eigen::RowMajor>>(
      theta, problem_.action_dim(), problem_.state_dim());
  return EpisodeOutcome::FromReturn(log_j_.LogJ(K) / problem_.kappa, 0);
}

std::unique_ptr<EpisodeSource> MakeExactLogJSource(const ExperimentModel& model) {
  return std::make_unique<ExactLogJSource>(ProblemOf(model.experiment()), model.policy());
}

}  // namespace bps::testing
