#include "control/lqr.h"

#include <Eigen/Dense>

#include "rollout/plant.h"

namespace bps {

LinearisedStep LineariseStep(const Plant& plant, const Eigen::VectorXd& s0,
                             const Eigen::VectorXd& a0) {
  const int ds = plant.state_dim();
  const int da = plant.action_dim();
  constexpr double kStep = 1e-6;
  Rng rng(0);  // a deterministic plant ignores it
  auto step = [&](const Eigen::VectorXd& s, const Eigen::VectorXd& a) {
    Eigen::VectorXd next(ds);
    plant.Step(s.data(), a.data(), next.data(), rng);
    return next;
  };
  LinearisedStep result{Eigen::MatrixXd(ds, ds), Eigen::MatrixXd(ds, da)};
  for (int k = 0; k < ds; ++k) {
    Eigen::VectorXd plus = s0, minus = s0;
    plus[k] += kStep;
    minus[k] -= kStep;
    result.A.col(k) = (step(plus, a0) - step(minus, a0)) / (2.0 * kStep);
  }
  for (int j = 0; j < da; ++j) {
    Eigen::VectorXd plus = a0, minus = a0;
    plus[j] += kStep;
    minus[j] -= kStep;
    result.B.col(j) = (step(s0, plus) - step(s0, minus)) / (2.0 * kStep);
  }
  return result;
}

Eigen::MatrixXd DiscreteLqrGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                int max_iterations) {
  Eigen::MatrixXd P = Q;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const Eigen::MatrixXd BtP = B.transpose() * P;
    const Eigen::MatrixXd K = (R + BtP * B).ldlt().solve(BtP * A);
    Eigen::MatrixXd next = Q + A.transpose() * P * (A - B * K);
    next = 0.5 * (next + next.transpose());  // keep P symmetric against rounding
    if (!next.allFinite()) return {};
    const bool converged = (next - P).norm() <= 1e-12 * next.norm();
    P = next;
    if (converged) {
      const Eigen::MatrixXd BtP_final = B.transpose() * P;
      return (R + BtP_final * B).ldlt().solve(BtP_final * A);
    }
  }
  return {};
}

}  // namespace bps
