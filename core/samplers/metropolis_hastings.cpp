#include "samplers/metropolis_hastings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>

#include "math/spd_check.h"
#include "samplers/gaussian_random_walk.h"

namespace bps {

namespace {

// IsValid, with the proposal covariance checked only if `check_proposal` (a caller-supplied
// proposal does not use it).
bool CheckOptions(const MetropolisHastingsOptions& options, bool check_proposal,
                  std::string* error) {
  const int d = options.dimension();
  const int& iterations = options.iterations;
  const Eigen::VectorXd& initial_theta = options.initial_theta;
  const Eigen::VectorXd& prior_mean = options.prior_mean;
  const Eigen::MatrixXd& proposal_cov = options.proposal_cov;
  const Eigen::MatrixXd& prior_cov = options.prior_cov;
  std::ostringstream message;
  std::string problem;
  if (iterations < 1) {
    message << "iterations: must be >= 1, got " << iterations;
  } else if (d < 1) {
    message << "initial_theta: must have at least one entry";
  } else if (!initial_theta.allFinite()) {
    message << "initial_theta: has a non-finite entry";
  } else if (prior_mean.size() != d) {
    message << "prior_mean: expected " << d << " entries, got " << prior_mean.size();
  } else if (!prior_mean.allFinite()) {
    message << "prior_mean: has a non-finite entry";
  } else if (check_proposal && !(problem = SpdProblem(proposal_cov, d)).empty()) {
    message << "proposal_cov: " << problem;
  } else if (!(problem = SpdProblem(prior_cov, d)).empty()) {
    message << "prior_cov: " << problem;
  } else if (options.chain < 0) {
    message << "chain: must be >= 0, got " << options.chain;
  } else {
    return true;
  }
  if (error != nullptr) *error = message.str();
  return false;
}

AbortableLogTarget NeverAborting(LogTarget log_target) {
  if (!log_target) throw std::invalid_argument("MetropolisHastings: no log-target");
  return [target = std::move(log_target)](const Eigen::VectorXd& theta, Rng& rng) {
    return LogTargetResult{target(theta, rng), false};
  };
}

// The default proposal; validates the options first so that a bad proposal_cov is reported by
// IsValid's message rather than by the Cholesky.
std::unique_ptr<Proposal> DefaultProposal(const MetropolisHastingsOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  return std::make_unique<GaussianRandomWalk>(options.proposal_cov);
}

}  // namespace

bool MetropolisHastingsOptions::IsValid(std::string* error) const {
  return CheckOptions(*this, true, error);
}

MetropolisHastings::MetropolisHastings(MetropolisHastingsOptions options, LogTarget log_target,
                                       std::uint64_t seed)
    : MetropolisHastings(options, NeverAborting(std::move(log_target)), DefaultProposal(options),
                         seed) {}

MetropolisHastings::MetropolisHastings(MetropolisHastingsOptions options,
                                       AbortableLogTarget log_target, std::uint64_t seed)
    : MetropolisHastings(options, std::move(log_target), DefaultProposal(options), seed) {}

MetropolisHastings::MetropolisHastings(MetropolisHastingsOptions options, LogTarget log_target,
                                       std::unique_ptr<Proposal> proposal, std::uint64_t seed)
    : MetropolisHastings(std::move(options), NeverAborting(std::move(log_target)),
                         std::move(proposal), seed) {}

MetropolisHastings::MetropolisHastings(MetropolisHastingsOptions options,
                                       AbortableLogTarget log_target,
                                       std::unique_ptr<Proposal> proposal, std::uint64_t seed)
    : options_(std::move(options)),
      log_target_(std::move(log_target)),
      proposal_(std::move(proposal)),
      rng_(seed) {
  std::string error;
  const bool check_proposal_cov = options_.proposal_cov.size() > 0;
  if (!CheckOptions(options_, check_proposal_cov, &error)) throw std::invalid_argument(error);
  if (!proposal_) throw std::invalid_argument("MetropolisHastings: no proposal");
  if (!log_target_) throw std::invalid_argument("MetropolisHastings: no log-target");
  const Eigen::LLT<Eigen::MatrixXd> prior_llt(options_.prior_cov);
  prior_precision_ = prior_llt.solve(Eigen::MatrixXd::Identity(options_.dimension(),
                                                               options_.dimension()));
  // log N normaliser: -d/2 log(2 pi) - 1/2 log det Sigma_mu, with log det from the Cholesky.
  const Eigen::MatrixXd prior_factor = prior_llt.matrixL();
  prior_log_normaliser_ = -0.5 * options_.dimension() * std::log(2.0 * std::numbers::pi) -
                          prior_factor.diagonal().array().log().sum();
}

double MetropolisHastings::LogPrior(const Eigen::VectorXd& theta) const {
  const Eigen::VectorXd centred = theta - options_.prior_mean;
  return prior_log_normaliser_ - 0.5 * centred.dot(prior_precision_ * centred);
}

LogTargetResult MetropolisHastings::EvaluateTarget(const Eigen::VectorXd& theta) {
  LogTargetResult result = log_target_(theta, rng_);
  if (result.aborted) {
    ++aborted_count_;
  } else if (std::isnan(result.log_j_hat)) {
    ++nan_count_;
    result.log_j_hat = -std::numeric_limits<double>::infinity();
  }
  return result;
}

void MetropolisHastings::Initialize() {
  samples_.clear();
  samples_.reserve(static_cast<std::size_t>(options_.iterations) + 1);
  accepted_ = 0;
  nan_count_ = 0;
  aborted_count_ = 0;
  proposal_->Reset(options_.initial_theta);
  ChainSample initial;
  initial.chain = options_.chain;
  initial.iteration = 0;
  initial.theta = options_.initial_theta;
  const LogTargetResult estimate = EvaluateTarget(initial.theta);
  initial.aborted = estimate.aborted;
  initial.log_j_hat =
      estimate.aborted ? -std::numeric_limits<double>::infinity() : estimate.log_j_hat;
  initial.log_prior = LogPrior(initial.theta);
  initial.accepted = false;  // no proposal at iteration 0
  samples_.push_back(std::move(initial));
}

bool MetropolisHastings::done() const { return iterations_done() >= options_.iterations; }

const ChainSample& MetropolisHastings::Step() {
  if (samples_.empty()) throw std::logic_error("MetropolisHastings::Step before Initialize");
  if (done()) throw std::logic_error("MetropolisHastings::Step after the last iteration");
  const ChainSample& current = samples_.back();
  proposal_->Propose(current.theta, rng_, &proposed_);
  if (proposed_.size() != current.theta.size()) {
    throw std::logic_error("MetropolisHastings: the proposal changed the dimension");
  }

  const double log_prior = LogPrior(proposed_);
  const LogTargetResult estimate = EvaluateTarget(proposed_);
  ChainSample next;
  next.chain = options_.chain;
  next.iteration = current.iteration + 1;
  next.accepted = false;
  if (estimate.aborted) {
    // No estimate, no decision: keep the state and its stored estimate, draw no u.
    next.aborted = true;
    next.theta = current.theta;
    next.log_j_hat = current.log_j_hat;
    next.log_prior = current.log_prior;
    proposal_->Observe(IterationInfo{options_.chain, next.iteration, current.theta, proposed_,
                                     std::numeric_limits<double>::quiet_NaN(), false, true});
    samples_.push_back(std::move(next));
    return samples_.back();
  }
  const double log_j_hat = estimate.log_j_hat;
  // The stored estimate of the current state is reused, never recomputed (Alg. 6). For a
  // symmetric proposal q cancels. A -inf current target accepts any finite proposal.
  double log_ratio = (log_prior + log_j_hat) - (current.log_prior + current.log_j_hat);
  if (!proposal_->is_symmetric()) log_ratio += proposal_->LogRatio(current.theta, proposed_);
  const double log_u = std::log(Uniform01(rng_));
  const bool accept =
      log_j_hat > -std::numeric_limits<double>::infinity() && log_u < log_ratio;

  next.accepted = accept;
  proposal_->Observe(IterationInfo{options_.chain, next.iteration, current.theta, proposed_,
                                   log_ratio, accept, false});
  if (accept) {
    next.theta = proposed_;
    next.log_j_hat = log_j_hat;
    next.log_prior = log_prior;
    ++accepted_;
  } else {
    next.theta = current.theta;
    next.log_j_hat = current.log_j_hat;
    next.log_prior = current.log_prior;
  }
  samples_.push_back(std::move(next));
  return samples_.back();
}

MetropolisHastingsState MetropolisHastings::SaveState() const {
  if (samples_.empty()) throw std::logic_error("MetropolisHastings::SaveState before Initialize");
  MetropolisHastingsState state;
  state.samples = samples_;
  state.accepted = accepted_;
  state.nan_count = nan_count_;
  state.aborted_count = aborted_count_;
  std::ostringstream rng;
  rng << rng_;
  state.rng = rng.str();
  state.proposal = proposal_->SaveState();
  return state;
}

void MetropolisHastings::Restore(const MetropolisHastingsState& state) {
  const auto refuse = [](const std::string& problem) {
    throw std::invalid_argument("chain state: " + problem);
  };
  const int rows = static_cast<int>(state.samples.size());
  if (rows < 1) refuse("no samples (not even the initial state)");
  if (rows > options_.iterations + 1) {
    refuse(std::to_string(rows - 1) + " iterations done, more than the run's " +
           std::to_string(options_.iterations));
  }
  for (int i = 0; i < rows; ++i) {
    const ChainSample& sample = state.samples[i];
    if (sample.iteration != i) {
      refuse("sample " + std::to_string(i) + " has iteration " + std::to_string(sample.iteration));
    }
    if (sample.theta.size() != options_.dimension() || !sample.theta.allFinite()) {
      refuse("sample " + std::to_string(i) + ": theta must have " +
             std::to_string(options_.dimension()) + " finite entries");
    }
    if (sample.chain != options_.chain) {
      refuse("sample " + std::to_string(i) + " is of chain " + std::to_string(sample.chain) +
             ", this is chain " + std::to_string(options_.chain));
    }
  }
  if (state.accepted < 0 || state.accepted > rows - 1 || state.nan_count < 0 ||
      state.aborted_count < 0 || state.aborted_count > rows) {
    refuse("counts out of range");
  }
  Rng rng;
  std::istringstream rng_text(state.rng);
  rng_text >> rng;
  if (rng_text.fail()) refuse("unreadable generator state");
  proposal_->Reset(options_.initial_theta);
  proposal_->RestoreState(state.proposal);
  rng_ = rng;
  samples_ = state.samples;
  samples_.reserve(static_cast<std::size_t>(options_.iterations) + 1);
  accepted_ = state.accepted;
  nan_count_ = state.nan_count;
  aborted_count_ = state.aborted_count;
}

ChainSummary MetropolisHastings::Summarize(double seconds) const {
  const int rows = static_cast<int>(samples_.size());
  Eigen::MatrixXd draws(rows, options_.dimension());
  for (int i = 0; i < rows; ++i) draws.row(i) = samples_[i].theta.transpose();
  // The last quarter of the chain after the initial state (the thesis' point estimate).
  const int first = rows - std::max(1, (rows - 1) / 4);
  ChainSummary summary = SummarizeDraws(draws, first);
  summary.chain = options_.chain;
  summary.iterations = iterations_done();
  int aborted_iterations = 0;  // iteration 0's abort is no iteration
  for (std::size_t i = 1; i < samples_.size(); ++i) aborted_iterations += samples_[i].aborted;
  summary.aborted = aborted_iterations;
  const int decided = summary.iterations - aborted_iterations;
  summary.acceptance_rate = decided > 0 ? static_cast<double>(accepted_) / decided : 0.0;
  summary.seconds = seconds;
  return summary;
}

}  // namespace bps
