#pragma once
/// Random-walk Metropolis-Hastings on theta (thesis Alg. 4) and, with an estimated target, the
/// pseudo-marginal MH of Alg. 6 / Alg. 10: the target is pi(theta) ~ mu(theta) J(theta) with a
/// Gaussian prior mu = N(m_mu, Sigma_mu) and log J (exact or an unbiased estimate's log) given
/// by a callback. The proposal is N(theta, Sigma_q) with a full covariance; the stored estimate
/// of the current state is never recomputed; a proposal is accepted when
///   log u < log mu(theta') + log J_hat' - log mu(theta) - log J_hat.
///
/// Steppable: Initialize() then Step() until done(); the caller stops between steps. The same
/// seed gives the same chain. Nothing here knows which plant runs.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rollout/random.h"
#include "samplers/chain_summary.h"

namespace bps {

struct MetropolisHastingsOptions {
  int iterations = 5000;            ///< K >= 1 proposals after the initial state
  Eigen::MatrixXd proposal_cov;     ///< Sigma_q, d x d, symmetric positive definite
  Eigen::VectorXd prior_mean;       ///< m_mu, d
  Eigen::MatrixXd prior_cov;        ///< Sigma_mu, d x d, symmetric positive definite
  Eigen::VectorXd initial_theta;    ///< theta^(0), d

  int dimension() const { return static_cast<int>(initial_theta.size()); }
  /// False, with `error` naming the field and the problem, when an option is invalid.
  bool IsValid(std::string* error) const;
};

/// log J(theta) or log of an unbiased estimate of it; may draw from `rng`. May return -inf
/// (then the proposal is rejected) but must not return NaN (treated as -inf and counted).
using LogTarget = std::function<double(const Eigen::VectorXd& theta, Rng& rng)>;

struct ChainSample {
  int iteration = 0;         ///< 0 for the initial state
  Eigen::VectorXd theta;     ///< the chain's state after this iteration
  double log_j_hat = 0.0;    ///< the stored log J_hat of that state
  double log_prior = 0.0;    ///< log mu(theta), normalised
  bool accepted = false;     ///< whether this iteration's proposal was accepted
};

class MetropolisHastings {
 public:
  /// Options must be valid (check IsValid first); throws std::invalid_argument otherwise.
  MetropolisHastings(MetropolisHastingsOptions options, LogTarget log_target, std::uint64_t seed);

  /// Evaluates the initial state (iteration 0). Must be called once before Step().
  void Initialize();
  /// One proposal and accept/reject; returns the new sample. Requires !done().
  const ChainSample& Step();
  bool done() const;

  int iterations_done() const { return static_cast<int>(samples_.size()) - 1; }
  const std::vector<ChainSample>& samples() const { return samples_; }
  int accepted_count() const { return accepted_; }
  /// NaN estimates seen (each treated as -inf, i.e. a rejection).
  int nan_count() const { return nan_count_; }
  const MetropolisHastingsOptions& options() const { return options_; }

  /// Acceptance, last-quarter mean and sd, ESS; `seconds` is the caller's wall time.
  ChainSummary Summarize(double seconds) const;

  /// log N(theta; m_mu, Sigma_mu), normalised.
  double LogPrior(const Eigen::VectorXd& theta) const;

 private:
  double EvaluateTarget(const Eigen::VectorXd& theta);

  MetropolisHastingsOptions options_;
  LogTarget log_target_;
  Rng rng_;
  Eigen::MatrixXd proposal_factor_;  // L L^T = Sigma_q (Cholesky)
  Eigen::MatrixXd prior_precision_;
  double prior_log_normaliser_ = 0.0;
  std::vector<ChainSample> samples_;
  int accepted_ = 0;
  int nan_count_ = 0;
};

}  // namespace bps
