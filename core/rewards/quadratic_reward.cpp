#include "rewards/quadratic_reward.h"

#include <utility>

namespace bps {

namespace {

bool IsDiagonal(const Eigen::MatrixXd& matrix) {
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
      if (i != j && matrix(i, j) != 0.0) return false;
    }
  }
  return true;
}

}  // namespace

QuadraticReward::QuadraticReward(Eigen::MatrixXd Q, Eigen::MatrixXd C, StateBox region,
                                 double failure)
    : Q_(std::move(Q)),
      C_(std::move(C)),
      region_(std::move(region)),
      failure_(failure),
      diagonal_(IsDiagonal(Q_) && IsDiagonal(C_)) {
  for (Eigen::Index k = 0; k < Q_.rows(); ++k) q_diagonal_.push_back(Q_(k, k));
  for (Eigen::Index j = 0; j < C_.rows(); ++j) c_diagonal_.push_back(C_(j, j));
}

double QuadraticReward::Evaluate(const double* s, const double* a) const {
  const Eigen::Index ds = Q_.rows();
  const Eigen::Index da = C_.rows();
  if (diagonal_) {
    double cost = 0.0;
    for (Eigen::Index k = 0; k < ds; ++k) cost += q_diagonal_[k] * s[k] * s[k];
    for (Eigen::Index j = 0; j < da; ++j) cost += c_diagonal_[j] * a[j] * a[j];
    return -cost;
  }
  Eigen::Map<const Eigen::VectorXd> state(s, ds);
  Eigen::Map<const Eigen::VectorXd> action(a, da);
  return -(state.dot(Q_ * state) + action.dot(C_ * action));
}

void QuadraticReward::EvaluateBatch(const double* s, int state_dim, const double* a,
                                    int action_dim, int count, double* r) const {
  if (!diagonal_) {
    Reward::EvaluateBatch(s, state_dim, a, action_dim, count, r);
    return;
  }
  // Component by component over all particles: each inner loop vectorises.
  for (int i = 0; i < count; ++i) r[i] = 0.0;
  for (int k = 0; k < state_dim; ++k) {
    const double weight = q_diagonal_[k];
    const double* component = s + k * count;
    for (int i = 0; i < count; ++i) r[i] -= weight * component[i] * component[i];
  }
  for (int j = 0; j < action_dim; ++j) {
    const double weight = c_diagonal_[j];
    const double* component = a + j * count;
    for (int i = 0; i < count; ++i) r[i] -= weight * component[i] * component[i];
  }
}

}  // namespace bps
