#pragma once
/// Random-walk Metropolis-Hastings on theta (thesis Alg. 4) and, with an estimated target, the
/// pseudo-marginal MH of Alg. 6 / Alg. 10: the target is pi(theta) ~ mu(theta) J(theta) with a
/// Gaussian prior mu = N(m_mu, Sigma_mu) and log J (exact or an unbiased estimate's log) given
/// by a callback. The proposal is a strategy (samplers/proposal.h), by default the Gaussian
/// random walk N(theta, Sigma_q) with a full covariance; the stored estimate of the current
/// state is never recomputed; a proposal is accepted when
///   log u < log mu(theta') + log J_hat' - log mu(theta) - log J_hat + log q(theta|theta') - log q(theta'|theta)
/// (the q terms cancel for a symmetric proposal and are then not computed).
///
/// An aborted estimate (a device episode stopped from outside, samplers/log_target.h) is no
/// decision: the iteration keeps the state and its stored estimate, draws no u, is marked
/// aborted and counted, and the proposal is neither accepted nor rejected.
///
/// Steppable: Initialize() then Step() until done(); the caller stops between steps. The same
/// seed gives the same chain. Nothing here knows which plant runs.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rollout/random.h"
#include "samplers/chain_summary.h"
#include "samplers/log_target.h"
#include "samplers/proposal.h"

namespace bps {

struct MetropolisHastingsOptions {
  int iterations = 5000;            ///< K >= 1 proposals after the initial state
  Eigen::MatrixXd proposal_cov;     ///< Sigma_q, d x d, symmetric positive definite
  Eigen::VectorXd prior_mean;       ///< m_mu, d
  Eigen::MatrixXd prior_cov;        ///< Sigma_mu, d x d, symmetric positive definite
  Eigen::VectorXd initial_theta;    ///< theta^(0), d
  /// Which chain this is, >= 0; copied into every ChainSample and IterationInfo so several
  /// chains can share one output without another layer. Does not change the draws.
  int chain = 0;

  int dimension() const { return static_cast<int>(initial_theta.size()); }
  /// False, with `error` naming the field and the problem, when an option is invalid.
  bool IsValid(std::string* error) const;
};

struct ChainSample {
  int iteration = 0;         ///< 0 for the initial state
  Eigen::VectorXd theta;     ///< the chain's state after this iteration
  double log_j_hat = 0.0;    ///< the stored log J_hat of that state
  double log_prior = 0.0;    ///< log mu(theta), normalised
  bool accepted = false;     ///< whether this iteration's proposal was accepted
  /// This iteration's estimate was aborted: no decision, the state and estimate are the
  /// previous iteration's. At iteration 0 the initial estimate was aborted; log_j_hat is then
  /// -inf, so the chain accepts the first finite proposal (as for a -inf initial estimate).
  bool aborted = false;
  int chain = 0;             ///< MetropolisHastingsOptions::chain
};

/// Everything a chain needs to continue exactly where it stopped: a checkpoint of a tuning
/// session (link/host/tuning_session.h). Restoring it and stepping on gives the same chain as
/// never having stopped, for the same estimates.
struct MetropolisHastingsState {
  std::vector<ChainSample> samples;  ///< iteration 0 .. the last one done
  int accepted = 0;
  int nan_count = 0;
  int aborted_count = 0;
  std::string rng;       ///< the generator's state as text (operator<< of std::mt19937_64)
  std::string proposal;  ///< Proposal::SaveState()
};

class MetropolisHastings {
 public:
  /// Options must be valid (check IsValid first); throws std::invalid_argument otherwise.
  /// The proposal is GaussianRandomWalk(options.proposal_cov).
  MetropolisHastings(MetropolisHastingsOptions options, LogTarget log_target, std::uint64_t seed);
  /// The same with a log-target that may abort (e.g. MakePmmhLogTarget over a device).
  MetropolisHastings(MetropolisHastingsOptions options, AbortableLogTarget log_target,
                     std::uint64_t seed);
  /// With a proposal strategy of the caller's (not null). options.proposal_cov is then unused
  /// and may be left empty (0 x 0); if set it must still be valid.
  MetropolisHastings(MetropolisHastingsOptions options, AbortableLogTarget log_target,
                     std::unique_ptr<Proposal> proposal, std::uint64_t seed);
  MetropolisHastings(MetropolisHastingsOptions options, LogTarget log_target,
                     std::unique_ptr<Proposal> proposal, std::uint64_t seed);

  /// Evaluates the initial state (iteration 0). Must be called once before Step().
  void Initialize();
  /// One proposal and accept/reject; returns the new sample. Requires !done().
  const ChainSample& Step();
  bool done() const;

  /// The chain so far; requires Initialize() (or Restore()).
  MetropolisHastingsState SaveState() const;
  /// Instead of Initialize(): continues from `state`. Throws std::invalid_argument, naming
  /// what does not fit, when `state` is not a state of this chain (no samples, more than
  /// iterations + 1, a theta of the wrong dimension or another chain's index, counts out of
  /// range, an unreadable generator or proposal state).
  void Restore(const MetropolisHastingsState& state);

  int iterations_done() const { return static_cast<int>(samples_.size()) - 1; }
  const std::vector<ChainSample>& samples() const { return samples_; }
  int accepted_count() const { return accepted_; }
  /// NaN estimates seen (each treated as -inf, i.e. a rejection).
  int nan_count() const { return nan_count_; }
  /// Aborted estimates seen (iterations with no decision, and an aborted initial estimate).
  int aborted_count() const { return aborted_count_; }
  int chain() const { return options_.chain; }
  const Proposal& proposal() const { return *proposal_; }
  const MetropolisHastingsOptions& options() const { return options_; }

  /// Acceptance, last-quarter mean and sd, ESS; `seconds` is the caller's wall time.
  ChainSummary Summarize(double seconds) const;

  /// log N(theta; m_mu, Sigma_mu), normalised.
  double LogPrior(const Eigen::VectorXd& theta) const;

 private:
  // The estimate at theta: NaN mapped to -inf and counted, aborts counted.
  LogTargetResult EvaluateTarget(const Eigen::VectorXd& theta);

  MetropolisHastingsOptions options_;
  AbortableLogTarget log_target_;
  std::unique_ptr<Proposal> proposal_;
  Rng rng_;
  Eigen::VectorXd proposed_;  // workspace
  Eigen::MatrixXd prior_precision_;
  double prior_log_normaliser_ = 0.0;
  std::vector<ChainSample> samples_;
  int accepted_ = 0;
  int nan_count_ = 0;
  int aborted_count_ = 0;
};

}  // namespace bps
