#include "plants/linear_gaussian.h"

#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace bps {

Eigen::MatrixXd CovarianceFactor(const Eigen::MatrixXd& covariance) {
  if (covariance.rows() != covariance.cols()) {
    throw std::invalid_argument("covariance is not square");
  }
  if (covariance.size() == 0) return covariance;
  const Eigen::MatrixXd symmetric = 0.5 * (covariance + covariance.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetric);
  Eigen::VectorXd eigenvalues = solver.eigenvalues();
  const double scale = std::max(1.0, eigenvalues.cwiseAbs().maxCoeff());
  if (eigenvalues.minCoeff() < -1e-12 * scale) {
    throw std::invalid_argument("covariance is not positive semi-definite");
  }
  eigenvalues = eigenvalues.cwiseMax(0.0);
  return solver.eigenvectors() * eigenvalues.cwiseSqrt().asDiagonal();
}

LinearGaussianPlant::LinearGaussianPlant(const LinearGaussianParameters& parameters)
    : parameters_(parameters) {
  const auto ds = parameters_.A.rows();
  if (parameters_.A.cols() != ds || parameters_.B.rows() != ds || parameters_.B.cols() < 1 ||
      parameters_.W.rows() != ds || parameters_.W.cols() != ds || parameters_.m0.size() != ds ||
      parameters_.S0.rows() != ds || parameters_.S0.cols() != ds || ds < 1) {
    throw std::invalid_argument("linear-Gaussian plant: matrix dimensions disagree");
  }
  noise_factor_ = CovarianceFactor(parameters_.W);
  initial_factor_ = CovarianceFactor(parameters_.S0);
}

std::vector<std::string> LinearGaussianPlant::state_names() const {
  std::vector<std::string> names;
  for (int k = 0; k < state_dim(); ++k) names.push_back("s" + std::to_string(k + 1));
  return names;
}

bool LinearGaussianPlant::Step(const double* s, const double* a, double* s_next,
                               Rng& rng) const {
  const int ds = state_dim();
  Eigen::Map<const Eigen::VectorXd> state(s, ds);
  Eigen::Map<const Eigen::VectorXd> action(a, action_dim());
  Eigen::VectorXd noise(ds);
  for (int k = 0; k < ds; ++k) noise[k] = StandardNormal(rng);
  Eigen::Map<Eigen::VectorXd>(s_next, ds) =
      parameters_.A * state + parameters_.B * action + noise_factor_ * noise;
  return !IsFailure(s_next);
}

void LinearGaussianPlant::SampleInitialState(double* s, Rng& rng) const {
  const int ds = state_dim();
  Eigen::VectorXd noise(ds);
  for (int k = 0; k < ds; ++k) noise[k] = StandardNormal(rng);
  Eigen::Map<Eigen::VectorXd>(s, ds) = parameters_.m0 + initial_factor_ * noise;
}

void LinearGaussianPlant::InitialStateFromNormals(const double* z, double* s) const {
  const int ds = state_dim();
  Eigen::Map<Eigen::VectorXd>(s, ds) =
      parameters_.m0 + initial_factor_ * Eigen::Map<const Eigen::VectorXd>(z, ds);
}

void LinearGaussianPlant::StepBatchWithNoise(const double* s, const double* a, int count,
                                             const double* z, double* s_next) const {
  // Structure-of-arrays rows are the columns of a ds x count matrix's transpose: component k
  // of all particles is one contiguous row of `count` values.
  const int ds = state_dim();
  const int da = action_dim();
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<const RowMajor> states(s, ds, count);
  Eigen::Map<const RowMajor> actions(a, da, count);
  Eigen::Map<const RowMajor> noise(z, ds, count);
  Eigen::Map<RowMajor>(s_next, ds, count) =
      parameters_.A * states + parameters_.B * actions + noise_factor_ * noise;
}

}  // namespace bps
