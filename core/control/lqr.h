#pragma once
/// Linearising a plant's step map and the discrete-time LQR gain for it: the reference a learned
/// policy is compared with (the ballbot's test run against the LQR of its linearisation, thesis
/// 5.4 motivates its sampler by the LQR's need for one).

#include <Eigen/Core>

namespace bps {

class Plant;

/// The step map s_next = f(s, a) linearised at (s0, a0) by central differences:
/// s_next ~ f(s0, a0) + A (s - s0) + B (a - a0). Steps of 1e-6 (state and action units): the
/// truncation error O(h^2 |f'''|) and the rounding error O(eps / h) are both ~1e-10 for plants
/// whose states are O(1).
struct LinearisedStep {
  Eigen::MatrixXd A;  ///< ds x ds
  Eigen::MatrixXd B;  ///< ds x da
};
LinearisedStep LineariseStep(const Plant& plant, const Eigen::VectorXd& s0,
                             const Eigen::VectorXd& a0);

/// The discrete LQR gain K minimising sum_t s_t^T Q s_t + a_t^T R a_t for s_{t+1} = A s_t + B a_t
/// with a_t = -K s_t, by iterating the Riccati equation until P changes by less than 1e-12
/// relative (at most `max_iterations`). Returns an empty matrix when it does not converge
/// (an unstabilisable pair).
Eigen::MatrixXd DiscreteLqrGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                int max_iterations = 200000);

}  // namespace bps
