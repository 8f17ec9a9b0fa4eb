#include "support/linear_gaussian_exact.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace bps::testing {

Eigen::VectorXd LinearGaussianProblem::theta() const {
  Eigen::VectorXd flat(K.size());
  for (Eigen::Index j = 0; j < K.rows(); ++j) {
    for (Eigen::Index k = 0; k < K.cols(); ++k) flat[j * K.cols() + k] = K(j, k);
  }
  return flat;
}

LinearGaussianProblem LinearGaussianProblem::WithTheta(const Eigen::VectorXd& flat) const {
  LinearGaussianProblem copy = *this;
  const int ds = state_dim();
  const int da = action_dim();
  if (flat.size() != ds * da) throw std::invalid_argument("theta has the wrong size");
  copy.K.resize(da, ds);
  for (int j = 0; j < da; ++j) {
    for (int k = 0; k < ds; ++k) copy.K(j, k) = flat[j * ds + k];
  }
  return copy;
}

Eigen::MatrixXd SymmetricSquareRoot(const Eigen::MatrixXd& covariance) {
  const Eigen::MatrixXd symmetric = 0.5 * (covariance + covariance.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetric);
  const Eigen::VectorXd eigenvalues = solver.eigenvalues().cwiseMax(0.0);
  return solver.eigenvectors() * eigenvalues.cwiseSqrt().asDiagonal();
}

GaussianFactor TrajectoryDistribution(const LinearGaussianProblem& problem) {
  const int ds = problem.state_dim();
  const int da = problem.action_dim();
  const int n = problem.horizon;
  if (n < 1) throw std::invalid_argument("horizon must be >= 1");
  // xi = (xi_1 [ds], e_1 [da], w_1 [ds], e_2 [da], ..., w_{n-1} [ds], e_n [da]).
  const int p = ds + n * da + (n - 1) * ds;
  const Eigen::MatrixXd initial_root = SymmetricSquareRoot(problem.S0);
  const Eigen::MatrixXd noise_root = SymmetricSquareRoot(problem.W);

  GaussianFactor z;
  z.mean = Eigen::VectorXd::Zero(n * (ds + da));
  z.factor = Eigen::MatrixXd::Zero(n * (ds + da), p);

  // s_t = state_mean + state_factor xi.
  Eigen::VectorXd state_mean = problem.m0;
  Eigen::MatrixXd state_factor = Eigen::MatrixXd::Zero(ds, p);
  state_factor.leftCols(ds) = initial_root;
  int column = ds;  // where the next noise block starts
  for (int t = 0; t < n; ++t) {
    const int row = t * (ds + da);
    z.mean.segment(row, ds) = state_mean;
    z.factor.middleRows(row, ds) = state_factor;
    // a_t = K s_t + sigma e_t.
    const Eigen::VectorXd action_mean = problem.K * state_mean;
    Eigen::MatrixXd action_factor = problem.K * state_factor;
    action_factor.middleCols(column, da) += problem.sigma * Eigen::MatrixXd::Identity(da, da);
    column += da;
    z.mean.segment(row + ds, da) = action_mean;
    z.factor.middleRows(row + ds, da) = action_factor;
    if (t + 1 == n) break;
    // s_{t+1} = A s_t + B a_t + w_t.
    state_mean = problem.A * state_mean + problem.B * action_mean;
    Eigen::MatrixXd next_factor = problem.A * state_factor + problem.B * action_factor;
    next_factor.middleCols(column, ds) += noise_root;
    column += ds;
    state_factor = next_factor;
  }
  return z;
}

Eigen::MatrixXd RewardWeight(const LinearGaussianProblem& problem) {
  const int ds = problem.state_dim();
  const int da = problem.action_dim();
  const int n = problem.horizon;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n * (ds + da), n * (ds + da));
  double discount = 1.0;
  for (int t = 0; t < n; ++t) {
    const int row = t * (ds + da);
    M.block(row, row, ds, ds) = problem.kappa * discount * problem.Q;
    M.block(row + ds, row + ds, da, da) = problem.kappa * discount * problem.C;
    discount *= problem.gamma;
  }
  return M;
}

double LogExpectedExpNegativeQuadratic(const GaussianFactor& z, const Eigen::MatrixXd& M) {
  const Eigen::MatrixXd& G = z.factor;
  const Eigen::Index p = G.cols();
  const Eigen::MatrixXd MG = M * G;
  // P = I + 2 G' M G is symmetric positive definite for M >= 0; S = G G' is never inverted.
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(p, p) + 2.0 * G.transpose() * MG;
  P = 0.5 * (P + P.transpose());
  const Eigen::LLT<Eigen::MatrixXd> llt(P);
  if (llt.info() != Eigen::Success) throw std::runtime_error("I + 2 G'MG is not positive definite");
  const double log_det = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  const Eigen::VectorXd Mm = M * z.mean;
  const Eigen::VectorXd b = 2.0 * G.transpose() * Mm;  // the linear term of the exponent in xi
  return -0.5 * log_det + 0.5 * b.dot(llt.solve(b)) - z.mean.dot(Mm);
}

double ExactLogJ(const LinearGaussianProblem& problem) {
  return LogExpectedExpNegativeQuadratic(TrajectoryDistribution(problem), RewardWeight(problem));
}

double ExactExpectedReturn(const LinearGaussianProblem& problem) {
  LinearGaussianProblem unit = problem;
  unit.kappa = 1.0;
  const GaussianFactor z = TrajectoryDistribution(unit);
  const Eigen::MatrixXd M = RewardWeight(unit);
  // E[z'Mz] = tr(M S) + m'M m, with tr(M G G') = tr(G'M G).
  return -((z.factor.transpose() * M * z.factor).trace() + z.mean.dot(M * z.mean));
}

LinearGaussianRollout::LinearGaussianRollout(const LinearGaussianProblem& problem)
    : problem_(problem),
      plant_(LinearGaussianParameters{problem.A, problem.B, problem.W, problem.m0, problem.S0,
                                      1.0}),
      policy_(problem.state_dim(), problem.action_dim(), problem.sigma),
      reward_(problem.Q, problem.C) {}

EpisodeModel LinearGaussianRollout::model() const {
  EpisodeModel model;
  model.plant = &plant_;
  model.policy = &policy_;
  model.reward = &reward_;
  model.horizon = problem_.horizon;
  model.gamma = problem_.gamma;
  model.kappa = problem_.kappa;
  return model;
}

LinearGaussianProblem DampedDoubleIntegrator(int horizon, double kappa) {
  LinearGaussianProblem p;
  p.A.resize(2, 2);
  p.A << 1.0, 0.1, 0.0, 0.95;
  p.B.resize(2, 1);
  p.B << 0.005, 0.1;
  p.W = Eigen::Vector2d(1e-3, 4e-3).asDiagonal();
  p.m0 = Eigen::Vector2d(1.0, 0.0);
  p.S0 = Eigen::Vector2d(0.09, 0.04).asDiagonal();
  p.K.resize(1, 2);
  p.K << -2.0, -1.5;
  p.sigma = 0.5;
  p.Q = Eigen::Vector2d(1.0, 0.1).asDiagonal();
  p.C = Eigen::MatrixXd::Constant(1, 1, 0.1);
  p.horizon = horizon;
  p.gamma = 0.95;
  p.kappa = kappa;
  return p;
}

LinearGaussianProblem ScalarSamplerProblem() {
  LinearGaussianProblem p;
  p.A = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.B = Eigen::MatrixXd::Constant(1, 1, 0.5);
  p.W = Eigen::MatrixXd::Constant(1, 1, 0.01);
  p.m0 = Eigen::VectorXd::Constant(1, 1.0);
  p.S0 = Eigen::MatrixXd::Constant(1, 1, 0.25);
  p.K = Eigen::MatrixXd::Constant(1, 1, 0.0);
  p.sigma = 0.3;
  p.Q = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.C = Eigen::MatrixXd::Constant(1, 1, 0.1);
  p.horizon = 10;
  p.gamma = 1.0;
  p.kappa = 0.5;
  return p;
}

}  // namespace bps::testing
