#pragma once
/// Adaptive Metropolis (thesis Alg. 8 as corrected in SPEC.md 6 item 7; Andrieu and Thoms 2008,
/// Alg. 4): a random walk whose scale and covariance learn from the chain, for posteriors of many
/// gains (the ballbot's 30) where hand-tuning Sigma_q is hopeless.
///
///  - Pre-run, iterations 1..pre_run: the fixed random walk N(theta, Sigma_q).
///  - Then, at adaptation step k = i - pre_run (k = 1, 2, ...), with lambda_k = (k + 1)^-a:
///        log s  += lambda_k (alpha_i - alpha*)         alpha_i = min(1, MH ratio), alpha* target
///        mu     += lambda_k (theta_i - mu)
///        Sigma  += lambda_k ((theta_i - mu)(theta_i - mu)^T - Sigma)   (mu before its update)
///    and proposals are N(theta, s Sigma). (k + 1) rather than k keeps the first step from
///    replacing Sigma by a rank-one matrix; sum lambda = inf and sum lambda^2 < inf for
///    a in (0.5, 1], as Robbins-Monro needs.
///  - Sigma starts as the pre-run's sample covariance (Sigma_q when the pre-run is too short or
///    its covariance is not positive definite), mu as the pre-run's mean, s as initial_scale
///    (2.38^2 / d by default).
///  - Sigma is kept symmetric positive definite: after each update `jitter` times its mean
///    diagonal is added to the diagonal until the Cholesky factorisation succeeds.
///  - After `freeze_after` (if > 0) nothing adapts any more: the chain is then a plain random
///    walk with the last s Sigma and its samples are those of a Markov chain with a fixed kernel.
///  - Aborted iterations (a device episode stopped from outside) change nothing.
///
/// The proposal depends on the current state only, given the adaptation state, so it is treated
/// as symmetric (the usual adaptive-MCMC convention; the adaptation's diminishing steps make the
/// chain ergodic, Andrieu and Thoms 2008, section 4).

#include <string>

#include <Eigen/Core>

#include "samplers/proposal.h"

namespace bps {

struct AdaptiveMetropolisOptions {
  int pre_run = 5000;                ///< iterations with the fixed Sigma_q first, >= 0
  double target_acceptance = 0.234;  ///< alpha*, in (0, 1)
  double step_exponent = 0.6;        ///< a in lambda_k = (k + 1)^-a, in (0.5, 1]
  double initial_scale = 0.0;        ///< s at the start of adaptation, > 0; 0 = 2.38^2 / d
  double jitter = 1e-9;              ///< relative diagonal jitter keeping Sigma definite, > 0
  int freeze_after = 0;              ///< last iteration that adapts; 0 = never freeze

  /// False, with the field's name and the allowed range in *error, for an invalid value.
  bool IsValid(std::string* error) const;
};

class AdaptiveMetropolis final : public Proposal {
 public:
  /// `proposal_cov` is Sigma_q (d x d, symmetric positive definite) and `options` must be
  /// valid; throws std::invalid_argument otherwise.
  AdaptiveMetropolis(const Eigen::MatrixXd& proposal_cov, AdaptiveMetropolisOptions options);

  void Reset(const Eigen::VectorXd& initial_theta) override;
  /// d standard normals z, then theta + L z, L the Cholesky factor of Sigma_q (pre-run) or of
  /// s Sigma (adapting or frozen).
  void Propose(const Eigen::VectorXd& current, Rng& rng, Eigen::VectorXd* proposed) override;
  bool is_symmetric() const override { return true; }
  void Observe(const IterationInfo& info) override;
  /// Exact (hexadecimal floats): a restored proposal continues bit for bit.
  std::string SaveState() const override;
  void RestoreState(const std::string& state) override;

  /// s, the global scale (the Robbins-Monro one; before adaptation its starting value).
  double scale() const;
  /// The covariance proposals are drawn with now: Sigma_q in the pre-run, s Sigma after.
  Eigen::MatrixXd proposal_covariance() const;
  const Eigen::VectorXd& mean() const { return mean_; }
  /// True from the end of the pre-run to freeze_after.
  bool adapting() const;
  const AdaptiveMetropolisOptions& options() const { return options_; }

 private:
  void StartAdaptation();
  void Refactor();  // factor_ from s Sigma, jittering Sigma until it is positive definite

  AdaptiveMetropolisOptions options_;
  Eigen::MatrixXd fixed_cov_;     // Sigma_q
  Eigen::MatrixXd fixed_factor_;  // its Cholesky factor
  int dimension_ = 0;
  int observed_ = 0;              // iterations observed (aborted ones not counted)
  // Welford sums over the pre-run's states.
  int pre_count_ = 0;
  Eigen::VectorXd pre_mean_;
  Eigen::MatrixXd pre_scatter_;
  // The adaptation.
  double log_scale_ = 0.0;
  Eigen::VectorXd mean_;
  Eigen::MatrixXd cov_;           // Sigma
  Eigen::MatrixXd factor_;        // Cholesky factor of s Sigma
  Eigen::VectorXd noise_, state_; // workspaces
};

}  // namespace bps
