// Step 4 of a tempered SMC stage (samplers/tempered_smc.h): the estimates, the K moves of one
// particle (plain pseudo-marginal, or correlated over the particle's normals u) and the stage's
// assembly in particle order.

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "samplers/tempered_smc.h"

namespace bps {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

// A log-target's value with NaN taken as -inf (counted); +inf is an error in the estimator.
double Checked(double log_j_hat, const Eigen::VectorXd& theta, SmcMovedParticle* counts) {
  if (std::isnan(log_j_hat)) {
    ++counts->nan;
    return kMinusInfinity;
  }
  if (log_j_hat == std::numeric_limits<double>::infinity()) {
    std::ostringstream message;
    message << "tempered SMC: the log-target returned +inf at theta = (" << theta.transpose()
            << "); an estimate of log J must be finite or -inf";
    throw std::runtime_error(message.str());
  }
  return log_j_hat;
}

// The MH decision at temperature beta; log_u from the particle's stream.
bool Accept(double log_u, double beta, double log_prior, double log_j, double proposed_log_prior,
            double proposed_log_j) {
  if (proposed_log_j == kMinusInfinity) return false;
  if (log_j == kMinusInfinity) return true;  // any finite proposal beats a zero target
  return log_u < proposed_log_prior + beta * proposed_log_j - log_prior - beta * log_j;
}

}  // namespace

double TemperedSmc::Evaluate(const Eigen::VectorXd& theta, Rng& rng, SmcMovedParticle* counts,
                             bool* aborted) const {
  ++counts->estimates;
  const LogTargetResult result = log_target_(theta, rng);
  *aborted = result.aborted;
  if (result.aborted) {
    ++counts->aborted;
    return kMinusInfinity;
  }
  return Checked(result.log_j_hat, theta, counts);
}

double TemperedSmc::Evaluate(const Eigen::VectorXd& theta, const Eigen::VectorXd& normals,
                             SmcMovedParticle* counts) const {
  ++counts->estimates;
  return Checked(noise_log_target_(theta, normals.data()), theta, counts);
}

SmcMovedParticle TemperedSmc::MoveParticle(const SmcStagePlan& plan, int particle) const {
  if (populations_.empty()) throw std::logic_error("TemperedSmc::MoveParticle before Initialize");
  const SmcPopulation& previous = populations_.back();
  const int m = options_.particles, d = options_.dimension();
  if (particle < 0 || particle >= m || static_cast<int>(plan.ancestors.size()) != m ||
      plan.factor.rows() != d || plan.factor.cols() != d) {
    throw std::invalid_argument("TemperedSmc::MoveParticle: particle " +
                                std::to_string(particle) + " or the plan does not fit");
  }
  // K pseudo-marginal moves at beta_s from the particle's own stream. Per move the stream
  // gives theta's d normals z, then (correlated runs) u's D normals eps, then the estimate's
  // own draws (runs without given normals), then the MH uniform.
  const double beta = plan.record.beta;
  const int ancestor = plan.ancestors[particle];
  const bool correlated = static_cast<bool>(noise_log_target_);
  const int noise_dimension = noise_dimension_;
  SmcMovedParticle moved;
  Rng rng(ParticleStreamSeed(seed_, plan.record.stage, particle));
  Eigen::VectorXd theta = previous.theta.row(ancestor).transpose();
  Eigen::VectorXd u;
  if (correlated) u = previous.noise.row(ancestor).transpose();  // resampling copies u
  double log_j = previous.log_j_hat[ancestor];
  double log_prior = LogPrior(theta);
  // u' = rho u + sqrt(1 - rho^2) eps keeps N(0, I) invariant (the proposal is reversible with
  // respect to it), so p(u) cancels from the acceptance ratio.
  const double rho = options_.rho, innovation = std::sqrt(1.0 - rho * rho);
  Eigen::VectorXd z(d), proposed(d), proposed_u(noise_dimension);
  for (int k = 0; k < options_.moves_per_stage; ++k) {
    for (int j = 0; j < d; ++j) z[j] = StandardNormal(rng);
    proposed = theta + plan.factor * z;
    const double proposed_log_prior = LogPrior(proposed);
    double proposed_log_j = kMinusInfinity;
    if (correlated) {
      for (int j = 0; j < noise_dimension; ++j) {
        proposed_u[j] = rho * u[j] + innovation * StandardNormal(rng);
      }
      proposed_log_j = Evaluate(proposed, proposed_u, &moved);
    } else {
      bool aborted = false;
      proposed_log_j = Evaluate(proposed, rng, &moved, &aborted);
      if (aborted) continue;  // no decision, no u drawn
    }
    ++moved.moves;
    const double log_u = std::log(Uniform01(rng));
    if (Accept(log_u, beta, log_prior, log_j, proposed_log_prior, proposed_log_j)) {
      theta = proposed;
      log_j = proposed_log_j;
      log_prior = proposed_log_prior;
      if (correlated) u.swap(proposed_u);  // proposed_u is overwritten by the next move
      ++moved.accepted;
    }
  }
  moved.theta = std::move(theta);
  moved.log_j_hat = log_j;
  moved.noise = std::move(u);
  return moved;
}

const SmcStageRecord& TemperedSmc::FinishStage(SmcStagePlan plan,
                                               std::vector<SmcMovedParticle> moved) {
  const int m = options_.particles, d = options_.dimension();
  if (static_cast<int>(moved.size()) != m) {
    throw std::invalid_argument("TemperedSmc::FinishStage: " + std::to_string(moved.size()) +
                                " moved particles, expected " + std::to_string(m));
  }
  if (plan.record.stage != static_cast<int>(stages_.size())) {
    throw std::invalid_argument("TemperedSmc::FinishStage: the plan is of stage " +
                                std::to_string(plan.record.stage) + ", this is stage " +
                                std::to_string(stages_.size()));
  }
  // Check every particle before changing anything, so a refused call leaves the sampler as it
  // was.
  for (int i = 0; i < m; ++i) {
    if (moved[i].theta.size() != d) {
      throw std::invalid_argument("TemperedSmc::FinishStage: particle " + std::to_string(i) +
                                  " has the wrong dimension");
    }
    if (moved[i].noise.size() != noise_dimension_) {
      throw std::invalid_argument(
          "TemperedSmc::FinishStage: particle " + std::to_string(i) + " carries " +
          std::to_string(moved[i].noise.size()) + " normals, expected " +
          std::to_string(noise_dimension_) + " (the run's noise_dimension)");
    }
  }
  SmcStageRecord& record = plan.record;
  SmcPopulation next;
  next.theta.resize(m, d);
  next.weights = Eigen::VectorXd::Constant(m, 1.0 / m);
  next.log_j_hat.resize(m);
  if (noise_log_target_) next.noise.resize(m, noise_dimension_);
  // Sums in particle order, whatever order the particles were moved in.
  for (int i = 0; i < m; ++i) {
    next.theta.row(i) = moved[i].theta.transpose();
    next.log_j_hat[i] = moved[i].log_j_hat;
    if (noise_log_target_) next.noise.row(i) = moved[i].noise.transpose();
    record.moves += moved[i].moves;
    record.accepted += moved[i].accepted;
    estimates_ += moved[i].estimates;
    aborted_ += moved[i].aborted;
    nan_ += moved[i].nan;
  }
  record.acceptance_rate =
      record.moves > 0 ? static_cast<double>(record.accepted) / record.moves : 0.0;
  record.estimates = estimates_;
  record.aborted = aborted_;
  record.nan = nan_;
  // Only the current population keeps its normals (M x D doubles; header).
  populations_.back().noise.resize(0, 0);
  stages_.push_back(record);
  populations_.push_back(std::move(next));
  return stages_.back();
}

const SmcStageRecord& TemperedSmc::Step() {
  SmcStagePlan plan = PlanStage();
  std::vector<SmcMovedParticle> moved;
  moved.reserve(static_cast<std::size_t>(options_.particles));
  for (int i = 0; i < options_.particles; ++i) moved.push_back(MoveParticle(plan, i));
  return FinishStage(std::move(plan), std::move(moved));
}

}  // namespace bps
