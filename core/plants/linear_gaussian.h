#pragma once
/// The linear-Gaussian test plant of SPEC.md 3.4:
///
///   s_{t+1} = A s_t + B a_t + w_t,   w_t ~ N(0, W),   s_1 ~ N(m0, S0),
///
/// any dimensions. With the linear policy and a quadratic reward the trajectory is jointly
/// Gaussian, so J(theta) and E[R] have closed forms: this is where estimators, samplers and
/// gradients are proven right. dt only labels the time axis.

#include <Eigen/Core>

#include "rollout/plant.h"

namespace bps {

struct LinearGaussianParameters {
  Eigen::MatrixXd A;   ///< ds x ds
  Eigen::MatrixXd B;   ///< ds x da
  Eigen::MatrixXd W;   ///< ds x ds, process-noise covariance, positive semi-definite
  Eigen::VectorXd m0;  ///< ds, initial mean
  Eigen::MatrixXd S0;  ///< ds x ds, initial covariance, positive semi-definite
  double dt = 1.0;     ///< s per step, for time axes only
};

class LinearGaussianPlant final : public Plant {
 public:
  /// Dimensions must agree and W, S0 be symmetric positive semi-definite; the experiment layer
  /// checks this and reports the field (throws std::invalid_argument here as a last guard).
  explicit LinearGaussianPlant(const LinearGaussianParameters& parameters);

  int state_dim() const override { return static_cast<int>(parameters_.A.rows()); }
  int action_dim() const override { return static_cast<int>(parameters_.B.cols()); }
  double dt() const override { return parameters_.dt; }
  std::vector<std::string> state_names() const override;

  bool Step(const double* s, const double* a, double* s_next, Rng& rng) const override;
  void SampleInitialState(double* s, Rng& rng) const override;
  /// s_1 = m0 + L0 z and s_next = A s + B a + L_W z with the Cholesky factors of S0 and W:
  /// one normal per state component for each.
  int initial_state_normals() const override { return state_dim(); }
  void InitialStateFromNormals(const double* z, double* s) const override;
  int process_noise_normals() const override { return state_dim(); }
  void StepBatchWithNoise(const double* s, const double* a, int count, const double* z,
                          double* s_next) const override;

  const LinearGaussianParameters& parameters() const { return parameters_; }

 private:
  LinearGaussianParameters parameters_;
  Eigen::MatrixXd noise_factor_;    // L with L L^T = W
  Eigen::MatrixXd initial_factor_;  // L with L L^T = S0
};

/// A factor L with L L^T = C for a symmetric positive semi-definite C (eigen-decomposition, so
/// singular C, e.g. zero noise, is fine). Throws std::invalid_argument if C has an eigenvalue
/// below -1e-12 |C|.
Eigen::MatrixXd CovarianceFactor(const Eigen::MatrixXd& covariance);

}  // namespace bps
