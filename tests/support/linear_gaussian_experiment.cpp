#include "support/linear_gaussian_experiment.h"

#include <utility>

#include "support/experiment_access.h"

namespace bps::testing {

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
