#include "support/linear_gaussian_gradient.h"

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>

namespace bps::testing {

ExpectedReturnGradient ExpectedReturnAndGradient(const LinearGaussianProblem& problem) {
  const int ds = problem.state_dim();
  const int da = problem.action_dim();
  const int d = ds * da;
  const Eigen::MatrixXd& A = problem.A;
  const Eigen::MatrixXd& B = problem.B;
  const Eigen::MatrixXd& K = problem.K;
  // Only the symmetric parts of Q and C enter s'Qs and a'Ca.
  const Eigen::MatrixXd Q = 0.5 * (problem.Q + problem.Q.transpose());
  const Eigen::MatrixXd C = 0.5 * (problem.C + problem.C.transpose());
  const double variance = problem.sigma * problem.sigma;
  const Eigen::MatrixXd closed = A + B * K;
  const Eigen::MatrixXd injected = variance * B * B.transpose() + problem.W;

  Eigen::VectorXd m = problem.m0;
  Eigen::MatrixXd S = problem.S0;
  std::vector<Eigen::VectorXd> dm(d, Eigen::VectorXd::Zero(ds));
  std::vector<Eigen::MatrixXd> dS(d, Eigen::MatrixXd::Zero(ds, ds));
  std::vector<Eigen::MatrixXd> dK(d, Eigen::MatrixXd::Zero(da, ds));
  for (int j = 0; j < da; ++j) {
    for (int k = 0; k < ds; ++k) dK[j * ds + k](j, k) = 1.0;
  }

  ExpectedReturnGradient result;
  result.gradient = Eigen::VectorXd::Zero(d);
  double discount = 1.0;
  for (int t = 1; t <= problem.horizon; ++t) {
    const Eigen::VectorXd ma = K * m;
    const Eigen::MatrixXd Sa = K * S * K.transpose() + variance * Eigen::MatrixXd::Identity(da, da);
    const double cost = (Q * S).trace() + m.dot(Q * m) + (C * Sa).trace() + ma.dot(C * ma);
    result.value -= discount * cost;
    for (int i = 0; i < d; ++i) {
      const Eigen::VectorXd dma = dK[i] * m + K * dm[i];
      const Eigen::MatrixXd KSdK = K * S * dK[i].transpose();
      const Eigen::MatrixXd dSa = KSdK + KSdK.transpose() + K * dS[i] * K.transpose();
      const double dcost = (Q * dS[i]).trace() + 2.0 * m.dot(Q * dm[i]) + (C * dSa).trace() +
                           2.0 * ma.dot(C * dma);
      result.gradient[i] -= discount * dcost;
    }
    if (t == problem.horizon) break;
    // Tangents first: they need m_t and S_t.
    for (int i = 0; i < d; ++i) {
      const Eigen::MatrixXd dclosed = B * dK[i];
      const Eigen::MatrixXd cross = dclosed * S * closed.transpose();
      dm[i] = closed * dm[i] + dclosed * m;
      dS[i] = cross + cross.transpose() + closed * dS[i] * closed.transpose();
    }
    m = closed * m;
    S = closed * S * closed.transpose() + injected;
    discount *= problem.gamma;
  }
  return result;
}

ExpectedReturnMaximum MaximiseExpectedReturn(const LinearGaussianProblem& problem,
                                             int max_iterations) {
  const int d = problem.state_dim() * problem.action_dim();
  Eigen::VectorXd theta = problem.theta();
  ExpectedReturnGradient current = ExpectedReturnAndGradient(problem);
  ExpectedReturnMaximum result;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    result.iterations = iteration;
    if (current.gradient.norm() <= 1e-11 * std::max(1.0, std::abs(current.value))) break;
    // Hessian by central differences of the exact gradient; h relative to |theta|.
    Eigen::MatrixXd hessian(d, d);
    for (int i = 0; i < d; ++i) {
      const double h = 1e-5 * std::max(1.0, std::abs(theta[i]));
      Eigen::VectorXd plus = theta, minus = theta;
      plus[i] += h;
      minus[i] -= h;
      hessian.col(i) = (ExpectedReturnAndGradient(problem.WithTheta(plus)).gradient -
                        ExpectedReturnAndGradient(problem.WithTheta(minus)).gradient) /
                       (2.0 * h);
    }
    hessian = 0.5 * (hessian + hessian.transpose());
    Eigen::VectorXd direction = current.gradient;  // ascent fallback
    const Eigen::LLT<Eigen::MatrixXd> negative(-hessian);
    if (negative.info() == Eigen::Success) direction = negative.solve(current.gradient);
    // Backtracking: accept the first step that increases E[R].
    double step = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 60; ++halving, step *= 0.5) {
      const Eigen::VectorXd candidate = theta + step * direction;
      const ExpectedReturnGradient trial = ExpectedReturnAndGradient(problem.WithTheta(candidate));
      if (std::isfinite(trial.value) && trial.value > current.value) {
        theta = candidate;
        current = trial;
        improved = true;
        break;
      }
    }
    if (!improved) break;  // at the maximum to rounding
  }
  result.theta = theta;
  result.value = current.value;
  result.gradient_norm = current.gradient.norm();
  return result;
}

}  // namespace bps::testing
