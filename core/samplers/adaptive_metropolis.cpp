#include "samplers/adaptive_metropolis.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <cstdlib>
#include <algorithm>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace bps {
namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

// Doubles as exact text: C99 hexadecimal floats.
void WriteDoubles(std::ostream& out, const double* values, int count) {
  for (int k = 0; k < count; ++k) out << ' ' << std::hexfloat << values[k];
}

void ReadDoubles(std::istream& in, double* values, int count) {
  for (int k = 0; k < count; ++k) {
    std::string word;
    in >> word;
    values[k] = std::strtod(word.c_str(), nullptr);
  }
}

}  // namespace

bool AdaptiveMetropolisOptions::IsValid(std::string* error) const {
  if (pre_run < 0) return Fail(error, "pre_run: must be >= 0");
  if (!(target_acceptance > 0.0 && target_acceptance < 1.0)) {
    return Fail(error, "target_acceptance: must be in (0, 1)");
  }
  if (!(step_exponent > 0.5 && step_exponent <= 1.0)) {
    return Fail(error, "step_exponent: must be in (0.5, 1]");
  }
  if (!(initial_scale >= 0.0 && std::isfinite(initial_scale))) {
    return Fail(error, "initial_scale: must be > 0 (or 0 for 2.38^2 / d)");
  }
  if (!(jitter > 0.0 && jitter < 1.0)) return Fail(error, "jitter: must be in (0, 1)");
  if (freeze_after < 0) return Fail(error, "freeze_after: must be >= 0 (0: never)");
  if (freeze_after > 0 && freeze_after <= pre_run) {
    return Fail(error, "freeze_after: must be after the pre-run (> pre_run), or 0");
  }
  return true;
}

AdaptiveMetropolis::AdaptiveMetropolis(const Eigen::MatrixXd& proposal_cov,
                                       AdaptiveMetropolisOptions options)
    : options_(options), fixed_cov_(proposal_cov) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument("AdaptiveMetropolis: " + error);
  const Eigen::LLT<Eigen::MatrixXd> llt(proposal_cov);
  if (proposal_cov.rows() < 1 || proposal_cov.rows() != proposal_cov.cols() ||
      llt.info() != Eigen::Success) {
    throw std::invalid_argument("AdaptiveMetropolis: Sigma_q must be symmetric positive definite");
  }
  fixed_factor_ = llt.matrixL();
  dimension_ = static_cast<int>(proposal_cov.rows());
  if (options_.initial_scale == 0.0) options_.initial_scale = 2.38 * 2.38 / dimension_;
  noise_.resize(dimension_);
  Reset(Eigen::VectorXd::Zero(dimension_));
}

void AdaptiveMetropolis::Reset(const Eigen::VectorXd& initial_theta) {
  if (initial_theta.size() != dimension_) {
    throw std::invalid_argument("AdaptiveMetropolis: expected a state of " +
                                std::to_string(dimension_) + " entries");
  }
  observed_ = 0;
  pre_count_ = 0;
  pre_mean_ = Eigen::VectorXd::Zero(dimension_);
  pre_scatter_ = Eigen::MatrixXd::Zero(dimension_, dimension_);
  log_scale_ = std::log(options_.initial_scale);
  mean_ = initial_theta;
  cov_ = fixed_cov_;
  if (options_.pre_run == 0) StartAdaptation();
}

bool AdaptiveMetropolis::adapting() const {
  return observed_ >= options_.pre_run &&
         (options_.freeze_after == 0 || observed_ < options_.freeze_after);
}

double AdaptiveMetropolis::scale() const { return std::exp(log_scale_); }

Eigen::MatrixXd AdaptiveMetropolis::proposal_covariance() const {
  if (observed_ < options_.pre_run) return fixed_cov_;
  return scale() * cov_;
}

void AdaptiveMetropolis::Propose(const Eigen::VectorXd& current, Rng& rng,
                                 Eigen::VectorXd* proposed) {
  if (current.size() != dimension_) {
    throw std::invalid_argument("AdaptiveMetropolis: expected a state of " +
                                std::to_string(dimension_) + " entries, got " +
                                std::to_string(current.size()));
  }
  for (int k = 0; k < dimension_; ++k) noise_[k] = StandardNormal(rng);
  const Eigen::MatrixXd& factor = observed_ < options_.pre_run ? fixed_factor_ : factor_;
  *proposed = current + factor * noise_;
}

void AdaptiveMetropolis::Observe(const IterationInfo& info) {
  if (info.aborted) return;  // no decision: nothing learned
  state_ = info.accepted ? info.proposed : info.current;
  ++observed_;
  if (observed_ <= options_.pre_run) {
    // Welford: the pre-run's mean and scatter matrix.
    ++pre_count_;
    const Eigen::VectorXd before = state_ - pre_mean_;
    pre_mean_ += before / pre_count_;
    pre_scatter_ += before * (state_ - pre_mean_).transpose();
    if (observed_ == options_.pre_run) StartAdaptation();
    return;
  }
  if (options_.freeze_after > 0 && observed_ > options_.freeze_after) return;
  const int k = observed_ - options_.pre_run;
  const double lambda = std::pow(k + 1.0, -options_.step_exponent);
  // alpha_i = min(1, ratio); a NaN ratio (never here: aborted returned above) counts as 0.
  const double ratio = info.log_acceptance_ratio;
  const double alpha = std::isnan(ratio) ? 0.0 : std::exp(std::min(0.0, ratio));
  log_scale_ += lambda * (alpha - options_.target_acceptance);
  const Eigen::VectorXd deviation = state_ - mean_;  // mu before its update
  mean_ += lambda * deviation;
  cov_ += lambda * (deviation * deviation.transpose() - cov_);
  Refactor();
}

void AdaptiveMetropolis::StartAdaptation() {
  if (pre_count_ > dimension_) {
    const Eigen::MatrixXd sample_cov = pre_scatter_ / (pre_count_ - 1);
    const Eigen::LLT<Eigen::MatrixXd> llt(sample_cov);
    // A pre-run that barely moved (a few accepted proposals) gives a singular covariance:
    // keep Sigma_q then, whose shape the user chose.
    if (llt.info() == Eigen::Success && sample_cov.diagonal().minCoeff() > 0.0) {
      cov_ = sample_cov;
      mean_ = pre_mean_;
    }
  }
  Refactor();
}

void AdaptiveMetropolis::Refactor() {
  cov_ = 0.5 * (cov_ + cov_.transpose());
  const double level = cov_.diagonal().cwiseAbs().mean();
  const double jitter = options_.jitter * (level > 0.0 ? level : 1.0);
  for (int attempt = 0; attempt < 60; ++attempt) {
    const Eigen::LLT<Eigen::MatrixXd> llt(scale() * cov_);
    if (llt.info() == Eigen::Success) {
      factor_ = llt.matrixL();
      return;
    }
    cov_.diagonal().array() += jitter * std::pow(2.0, attempt);
  }
  // Only a non-finite Sigma gets here (NaN states): fall back to Sigma_q's shape.
  cov_ = fixed_cov_;
  factor_ = Eigen::LLT<Eigen::MatrixXd>(scale() * cov_).matrixL();
}

std::string AdaptiveMetropolis::SaveState() const {
  std::ostringstream out;
  out << "adaptive_metropolis " << dimension_ << ' ' << observed_ << ' ' << pre_count_;
  WriteDoubles(out, &log_scale_, 1);
  WriteDoubles(out, pre_mean_.data(), dimension_);
  WriteDoubles(out, pre_scatter_.data(), dimension_ * dimension_);
  WriteDoubles(out, mean_.data(), dimension_);
  WriteDoubles(out, cov_.data(), dimension_ * dimension_);
  return out.str();
}

void AdaptiveMetropolis::RestoreState(const std::string& state) {
  std::istringstream in(state);
  std::string tag;
  int dimension = 0, observed = 0, pre_count = 0;
  in >> tag >> dimension >> observed >> pre_count;
  if (!in || tag != "adaptive_metropolis" || dimension != dimension_ || observed < 0 ||
      pre_count < 0) {
    throw std::invalid_argument("AdaptiveMetropolis: not a saved state of this proposal");
  }
  observed_ = observed;
  pre_count_ = pre_count;
  ReadDoubles(in, &log_scale_, 1);
  ReadDoubles(in, pre_mean_.data(), dimension_);
  ReadDoubles(in, pre_scatter_.data(), dimension_ * dimension_);
  ReadDoubles(in, mean_.data(), dimension_);
  ReadDoubles(in, cov_.data(), dimension_ * dimension_);
  if (!in) throw std::invalid_argument("AdaptiveMetropolis: a saved state cut short");
  Refactor();
}

}  // namespace bps
