#include "samplers/metropolis_hastings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace bps {

namespace {

bool AllFinite(const Eigen::MatrixXd& matrix) { return matrix.allFinite(); }

// Empty if `matrix` is a d x d symmetric positive definite matrix, else the problem.
std::string CheckSpd(const Eigen::MatrixXd& matrix, int d) {
  std::ostringstream problem;
  if (matrix.rows() != d || matrix.cols() != d) {
    problem << "expected a " << d << "x" << d << " matrix, got " << matrix.rows() << "x"
            << matrix.cols();
  } else if (!AllFinite(matrix)) {
    problem << "has a non-finite entry";
  } else if ((matrix - matrix.transpose()).cwiseAbs().maxCoeff() >
             1e-12 * std::max(1.0, matrix.cwiseAbs().maxCoeff())) {
    problem << "is not symmetric";
  } else if (Eigen::LLT<Eigen::MatrixXd>(matrix).info() != Eigen::Success) {
    problem << "is not positive definite";
  }
  return problem.str();
}

}  // namespace

bool MetropolisHastingsOptions::IsValid(std::string* error) const {
  const int d = dimension();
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
  } else if (!(problem = CheckSpd(proposal_cov, d)).empty()) {
    message << "proposal_cov: " << problem;
  } else if (!(problem = CheckSpd(prior_cov, d)).empty()) {
    message << "prior_cov: " << problem;
  } else {
    return true;
  }
  if (error != nullptr) *error = message.str();
  return false;
}

MetropolisHastings::MetropolisHastings(MetropolisHastingsOptions options, LogTarget log_target,
                                       std::uint64_t seed)
    : options_(std::move(options)), log_target_(std::move(log_target)), rng_(seed) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
  proposal_factor_ = Eigen::LLT<Eigen::MatrixXd>(options_.proposal_cov).matrixL();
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

double MetropolisHastings::EvaluateTarget(const Eigen::VectorXd& theta) {
  const double value = log_target_(theta, rng_);
  if (std::isnan(value)) {
    ++nan_count_;
    return -std::numeric_limits<double>::infinity();
  }
  return value;
}

void MetropolisHastings::Initialize() {
  samples_.clear();
  samples_.reserve(static_cast<std::size_t>(options_.iterations) + 1);
  accepted_ = 0;
  nan_count_ = 0;
  ChainSample initial;
  initial.iteration = 0;
  initial.theta = options_.initial_theta;
  initial.log_j_hat = EvaluateTarget(initial.theta);
  initial.log_prior = LogPrior(initial.theta);
  initial.accepted = false;  // no proposal at iteration 0
  samples_.push_back(std::move(initial));
}

bool MetropolisHastings::done() const { return iterations_done() >= options_.iterations; }

const ChainSample& MetropolisHastings::Step() {
  if (samples_.empty()) throw std::logic_error("MetropolisHastings::Step before Initialize");
  if (done()) throw std::logic_error("MetropolisHastings::Step after the last iteration");
  const ChainSample& current = samples_.back();
  const int d = options_.dimension();
  Eigen::VectorXd noise(d);
  for (int k = 0; k < d; ++k) noise[k] = StandardNormal(rng_);
  Eigen::VectorXd proposal = current.theta + proposal_factor_ * noise;

  const double log_prior = LogPrior(proposal);
  const double log_j_hat = EvaluateTarget(proposal);
  // The stored estimate of the current state is reused, never recomputed (Alg. 6). The
  // proposal is symmetric, so q cancels. A -inf current target accepts any finite proposal.
  const double log_ratio = (log_prior + log_j_hat) - (current.log_prior + current.log_j_hat);
  const double log_u = std::log(Uniform01(rng_));
  const bool accept =
      log_j_hat > -std::numeric_limits<double>::infinity() && log_u < log_ratio;

  ChainSample next;
  next.iteration = current.iteration + 1;
  next.accepted = accept;
  if (accept) {
    next.theta = std::move(proposal);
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

ChainSummary MetropolisHastings::Summarize(double seconds) const {
  const int rows = static_cast<int>(samples_.size());
  Eigen::MatrixXd draws(rows, options_.dimension());
  for (int i = 0; i < rows; ++i) draws.row(i) = samples_[i].theta.transpose();
  // The last quarter of the chain after the initial state (the thesis' point estimate).
  const int first = rows - std::max(1, (rows - 1) / 4);
  ChainSummary summary = SummarizeDraws(draws, first);
  summary.iterations = iterations_done();
  summary.acceptance_rate =
      summary.iterations > 0 ? static_cast<double>(accepted_) / summary.iterations : 0.0;
  summary.seconds = seconds;
  return summary;
}

}  // namespace bps
