#pragma once
/// The quadratic reward (thesis eq. 5.13): r = -(s^T Q s + a^T C a). With a region it is the
/// bounded quadratic reward of eq. (5.18), (5.19) and (6.1): outside the box the step is a
/// failure, earns `failure` (default -1e8) and ends the episode. Without a region a plant
/// failure (a non-finite state) earns `failure` too.

#include <vector>

#include <Eigen/Core>

#include "rewards/state_box.h"
#include "rollout/reward.h"

namespace bps {

class QuadraticReward final : public Reward {
 public:
  /// Q: ds x ds, C: da x da, both symmetric positive semi-definite (checked by the experiment
  /// layer).
  QuadraticReward(Eigen::MatrixXd Q, Eigen::MatrixXd C, StateBox region = {},
                  double failure = -1e8);

  double Evaluate(const double* s, const double* a) const override;
  void EvaluateBatch(const double* s, int state_dim, const double* a, int action_dim, int count,
                     double* r) const override;
  bool IsOutsideRegion(const double* s) const override { return !region_.Contains(s); }
  bool has_region() const override { return !region_.bounds.empty(); }
  double failure_reward() const override { return failure_; }
  bool ends_on_failure() const override { return true; }
  std::string name() const override {
    return region_.bounds.empty() ? "quadratic" : "bounded_quadratic";
  }

  const Eigen::MatrixXd& Q() const { return Q_; }
  const Eigen::MatrixXd& C() const { return C_; }

 private:
  Eigen::MatrixXd Q_;
  Eigen::MatrixXd C_;
  StateBox region_;
  double failure_;
  bool diagonal_;  // Q and C diagonal: the common case, evaluated without the full products
  std::vector<double> q_diagonal_;
  std::vector<double> c_diagonal_;
};

}  // namespace bps
