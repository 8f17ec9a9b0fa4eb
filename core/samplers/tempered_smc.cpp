#include "samplers/tempered_smc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>

#include "filters/resampling.h"
#include "math/log_sum_exp.h"
#include "math/split_mix64.h"
#include "math/spd_check.h"
#include "samplers/tempering_schedule.h"

namespace bps {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();


std::string CheckSchedule(const std::vector<double>& schedule, double final_beta) {
  std::ostringstream problem;
  for (std::size_t s = 0; s < schedule.size(); ++s) {
    if (!std::isfinite(schedule[s])) {
      problem << "entry " << s << " is not finite";
    } else if (s == 0 && !(schedule[s] > 0.0)) {
      problem << "must start above 0, got " << schedule[s];
    } else if (s > 0 && !(schedule[s] > schedule[s - 1])) {
      problem << "must increase strictly, entry " << s << " (" << schedule[s]
              << ") follows " << schedule[s - 1];
    } else {
      continue;
    }
    return problem.str();
  }
  if (!schedule.empty() && schedule.back() != final_beta) {
    problem << "must end at final_beta = " << final_beta << ", ends at " << schedule.back();
  }
  return problem.str();
}

// The prior's Cholesky factor, precision and log normaliser, after checking the options (the
// constructors' common part; throws std::invalid_argument with the IsValid message).
struct PriorFactors {
  Eigen::MatrixXd factor, precision;
  double log_normaliser = 0.0;
};

PriorFactors FactorPrior(const TemperedSmcOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const int d = options.dimension();
  const Eigen::LLT<Eigen::MatrixXd> prior_llt(options.prior_cov);
  PriorFactors prior;
  prior.factor = prior_llt.matrixL();
  prior.precision = prior_llt.solve(Eigen::MatrixXd::Identity(d, d));
  // log N normaliser: -d/2 log(2 pi) - 1/2 log det Sigma_mu, log det from the Cholesky.
  prior.log_normaliser = -0.5 * d * std::log(2.0 * std::numbers::pi) -
                         prior.factor.diagonal().array().log().sum();
  return prior;
}

AbortableLogTarget NeverAborting(LogTarget log_target) {
  if (!log_target) throw std::invalid_argument("TemperedSmc: no log-target");
  return [target = std::move(log_target)](const Eigen::VectorXd& theta, Rng& rng) {
    return LogTargetResult{target(theta, rng), false};
  };
}


}  // namespace

double TemperedSmcOptions::scale() const {
  return proposal_scale > 0.0 ? proposal_scale : 2.38 / std::sqrt(std::max(1, dimension()));
}

bool TemperedSmcOptions::IsValid(std::string* error) const {
  const int d = dimension();
  std::ostringstream message;
  std::string problem;
  if (particles < 2) {
    message << "particles: must be >= 2, got " << particles;
  } else if (!(target_ess_fraction > 0.0 && target_ess_fraction < 1.0)) {
    message << "target_ess_fraction: must be in (0, 1), got " << target_ess_fraction;
  } else if (!(ess_tolerance > 0.0 && ess_tolerance <= 0.1)) {
    message << "ess_tolerance: must be in (0, 0.1], got " << ess_tolerance;
  } else if (!(final_beta > 0.0 && std::isfinite(final_beta))) {
    message << "final_beta: must be > 0 and finite, got " << final_beta;
  } else if (!(problem = CheckSchedule(schedule, final_beta)).empty()) {
    message << "schedule: " << problem;
  } else if (moves_per_stage < 1) {
    message << "moves_per_stage: must be >= 1, got " << moves_per_stage;
  } else if (!(proposal_scale >= 0.0 && std::isfinite(proposal_scale))) {
    message << "proposal_scale: must be >= 0 and finite (0: 2.38 / sqrt(d)), got "
            << proposal_scale;
  } else if (!(covariance_jitter > 0.0 && std::isfinite(covariance_jitter))) {
    message << "covariance_jitter: must be > 0 and finite, got " << covariance_jitter;
  } else if (max_stages < 1) {
    message << "max_stages: must be >= 1, got " << max_stages;
  } else if (!(rho >= 0.0 && rho < 1.0)) {
    message << "rho: must be in [0, 1), got " << rho;
  } else if (d < 1) {
    message << "prior_mean: must have at least one entry";
  } else if (!prior_mean.allFinite()) {
    message << "prior_mean: has a non-finite entry";
  } else if (!(problem = SpdProblem(prior_cov, d)).empty()) {
    message << "prior_cov: " << problem;
  } else {
    return true;
  }
  if (error != nullptr) *error = message.str();
  return false;
}

std::uint64_t ParticleStreamSeed(std::uint64_t seed, int stage, int particle) {
  const std::uint64_t stage_seed =
      SplitMix64(SplitMix64(seed) ^ static_cast<std::uint64_t>(stage));
  // particle + 1 >= 0, so the resampling stream (-1) maps to 0 and particle i to i + 1.
  return SplitMix64(stage_seed ^ static_cast<std::uint64_t>(std::int64_t{particle} + 1));
}

std::string SmcStageRecord::BriefReport() const {
  std::ostringstream line;
  line.setf(std::ios::fixed);
  line.precision(4);
  line << "stage " << stage << ": beta " << beta;
  line.precision(1);
  line << ", ESS " << 100.0 * ess_fraction << "%" << (capped ? " (capped)" : "")
       << ", acceptance " << 100.0 * acceptance_rate << "%";
  line.precision(4);
  line << ", log Z " << log_evidence << ", " << estimates << " estimates";
  if (aborted > 0) line << ", " << aborted << " aborted";
  if (nan > 0) line << ", " << nan << " NaN";
  return line.str();
}

Eigen::VectorXd SmcPopulation::WeightedMean() const { return theta.transpose() * weights; }

Eigen::MatrixXd SmcPopulation::WeightedCovariance() const {
  const Eigen::MatrixXd centred = theta.rowwise() - WeightedMean().transpose();
  return centred.transpose() * weights.asDiagonal() * centred;
}

TemperedSmc::TemperedSmc(TemperedSmcOptions options, LogTarget log_target, std::uint64_t seed)
    : TemperedSmc(std::move(options), NeverAborting(std::move(log_target)), seed) {}

TemperedSmc::TemperedSmc(TemperedSmcOptions options, AbortableLogTarget log_target,
                         std::uint64_t seed)
    : options_(std::move(options)), log_target_(std::move(log_target)), seed_(seed) {
  PriorFactors prior = FactorPrior(options_);
  if (options_.rho > 0.0) {
    std::ostringstream message;
    message << "rho: " << options_.rho
            << " > 0 needs given normals (the NoiseLogTarget constructor); this log-target "
               "draws its own randomness, so rho must be 0";
    throw std::invalid_argument(message.str());
  }
  if (!log_target_) throw std::invalid_argument("TemperedSmc: no log-target");
  prior_factor_ = std::move(prior.factor);
  prior_precision_ = std::move(prior.precision);
  prior_log_normaliser_ = prior.log_normaliser;
}

TemperedSmc::TemperedSmc(TemperedSmcOptions options, NoiseLogTarget log_target,
                         int noise_dimension, std::uint64_t seed)
    : options_(std::move(options)),
      noise_log_target_(std::move(log_target)),
      noise_dimension_(noise_dimension),
      seed_(seed) {
  PriorFactors prior = FactorPrior(options_);
  if (!noise_log_target_) {
    throw std::invalid_argument("TemperedSmc: no log-target (an empty NoiseLogTarget)");
  }
  if (noise_dimension_ < 1) {
    throw std::invalid_argument("TemperedSmc: noise_dimension must be >= 1, got " +
                                std::to_string(noise_dimension_));
  }
  prior_factor_ = std::move(prior.factor);
  prior_precision_ = std::move(prior.precision);
  prior_log_normaliser_ = prior.log_normaliser;
}

double TemperedSmc::LogPrior(const Eigen::VectorXd& theta) const {
  const Eigen::VectorXd centred = theta - options_.prior_mean;
  return prior_log_normaliser_ - 0.5 * centred.dot(prior_precision_ * centred);
}

void TemperedSmc::Initialize() {
  const int m = options_.particles, d = options_.dimension();
  stages_.clear();
  populations_.clear();
  estimates_ = 0;
  aborted_ = 0;
  nan_ = 0;
  SmcPopulation population;
  population.theta.resize(m, d);
  population.weights = Eigen::VectorXd::Constant(m, 1.0 / m);
  population.log_j_hat.resize(m);
  if (noise_log_target_) population.noise.resize(m, noise_dimension_);
  Eigen::VectorXd z(d), u(noise_dimension_);
  SmcMovedParticle counts;
  for (int i = 0; i < m; ++i) {
    // theta's d normals first, then (correlated runs) u's D: the same theta as a run without
    // given normals with the same seed.
    Rng rng(ParticleStreamSeed(seed_, 0, i));
    for (int k = 0; k < d; ++k) z[k] = StandardNormal(rng);
    const Eigen::VectorXd theta = options_.prior_mean + prior_factor_ * z;
    population.theta.row(i) = theta.transpose();
    if (noise_log_target_) {
      for (int k = 0; k < noise_dimension_; ++k) u[k] = StandardNormal(rng);
      population.noise.row(i) = u.transpose();
      population.log_j_hat[i] = Evaluate(theta, u, &counts);
    } else {
      // An aborted initial estimate stays -inf (header): Evaluate returns -inf for it.
      bool aborted = false;
      population.log_j_hat[i] = Evaluate(theta, rng, &counts, &aborted);
    }
  }
  estimates_ += counts.estimates;
  aborted_ += counts.aborted;
  nan_ += counts.nan;
  SmcStageRecord record;
  record.estimates = estimates_;
  record.aborted = aborted_;
  record.nan = nan_;
  stages_.push_back(record);
  populations_.push_back(std::move(population));
}

bool TemperedSmc::done() const {
  return !stages_.empty() && stages_.back().beta == options_.final_beta;
}

double TemperedSmc::beta() const {
  if (stages_.empty()) throw std::logic_error("TemperedSmc::beta before Initialize");
  return stages_.back().beta;
}

double TemperedSmc::log_evidence() const {
  if (stages_.empty()) throw std::logic_error("TemperedSmc::log_evidence before Initialize");
  return stages_.back().log_evidence;
}

const SmcPopulation& TemperedSmc::population() const {
  if (populations_.empty()) throw std::logic_error("TemperedSmc::population before Initialize");
  return populations_.back();
}

double TemperedSmc::NextBeta(const std::vector<double>& log_j_hat, int stage,
                             SmcStageRecord* record) const {
  const double beta = stages_.back().beta;
  if (!options_.schedule.empty()) return options_.schedule[stage - 1];
  std::vector<double> log_weights(log_j_hat.size());
  for (std::size_t i = 0; i < log_j_hat.size(); ++i) {
    log_weights[i] = std::log(populations_.back().weights[static_cast<Eigen::Index>(i)]);
  }
  const NextTemperature next =
      FindNextTemperature(log_weights, log_j_hat, beta, options_.final_beta,
                          options_.target_ess_fraction, options_.ess_tolerance);
  record->capped = next.capped;
  return next.beta;
}

SmcStagePlan TemperedSmc::PlanStage() const {
  if (stages_.empty()) {
    throw std::logic_error("TemperedSmc: a stage (Step or PlanStage) before Initialize");
  }
  if (done()) {
    throw std::logic_error("TemperedSmc: a stage (Step or PlanStage) after the final beta");
  }
  const int stage = static_cast<int>(stages_.size());
  const double previous_beta = stages_.back().beta;
  if (options_.schedule.empty() && stage > options_.max_stages) {
    std::ostringstream message;
    message << "tempered SMC: " << options_.max_stages << " stages (max_stages) reached at beta = "
            << previous_beta << ", below final_beta = " << options_.final_beta;
    throw std::runtime_error(message.str());
  }
  const int m = options_.particles, d = options_.dimension();
  const SmcPopulation& previous = populations_.back();
  std::vector<double> log_j_hat(previous.log_j_hat.data(), previous.log_j_hat.data() + m);
  const auto all_zero = [&](double beta) {
    std::ostringstream message;
    message << "tempered SMC: stage " << stage << " (beta " << previous_beta << " -> " << beta
            << "): every particle has zero weight (every log J_hat is -inf)";
    throw std::runtime_error(message.str());
  };
  if (std::none_of(log_j_hat.begin(), log_j_hat.end(),
                   [](double value) { return value > kMinusInfinity; })) {
    all_zero(previous_beta);
  }

  SmcStagePlan plan;
  SmcStageRecord& record = plan.record;
  record.stage = stage;
  record.beta = NextBeta(log_j_hat, stage, &record);
  const double delta = record.beta - previous_beta;

  // Reweighting: log(W_i w_i), w_i = J_hat_i^delta (0 for J_hat = 0), and the stage's factor
  // of Z, sum_i W_i w_i, in log-sum-exp form.
  std::vector<double> log_before(m), log_after(m);
  for (int i = 0; i < m; ++i) {
    log_before[i] = std::log(previous.weights[i]);
    log_after[i] =
        log_j_hat[i] == kMinusInfinity ? kMinusInfinity : log_before[i] + delta * log_j_hat[i];
  }
  const double log_sum_after = LogSumExp(log_after);
  if (log_sum_after == kMinusInfinity) all_zero(record.beta);
  record.log_evidence = stages_.back().log_evidence + log_sum_after - LogSumExp(log_before);
  std::vector<double> weights(m);
  double sum_squares = 0.0;
  for (int i = 0; i < m; ++i) {
    weights[i] = std::exp(log_after[i] - log_sum_after);
    sum_squares += weights[i] * weights[i];
  }
  record.ess_fraction = 1.0 / (m * sum_squares);

  // The random walk's factor from the reweighted population (before resampling, which only
  // adds noise to the covariance).
  SmcPopulation reweighted;
  reweighted.theta = previous.theta;
  reweighted.weights = Eigen::Map<const Eigen::VectorXd>(weights.data(), m);
  const double c = options_.scale();
  const Eigen::MatrixXd population_cov = reweighted.WeightedCovariance();
  Eigen::MatrixXd& factor = plan.factor;
  double jitter = options_.covariance_jitter;
  // c^2 Sigma_hat is positive semi-definite up to rounding; the jitter makes it definite. A
  // rounding error larger than the jitter (theta of a huge scale) is met by a larger jitter.
  for (int attempt = 0; attempt < 30 && factor.size() == 0; ++attempt, jitter *= 10.0) {
    const Eigen::LLT<Eigen::MatrixXd> llt(c * c * population_cov +
                                          jitter * Eigen::MatrixXd::Identity(d, d));
    if (llt.info() == Eigen::Success) factor = llt.matrixL();
  }
  if (factor.size() == 0 || !factor.allFinite()) {
    std::ostringstream message;
    message << "tempered SMC: stage " << stage << ": the population covariance is not usable";
    throw std::runtime_error(message.str());
  }

  // Systematic resampling at every stage (header), from the stage's own stream.
  plan.ancestors.resize(m);
  Rng resampling_rng(ParticleStreamSeed(seed_, stage, -1));
  Resample(Resampling::kSystematic, weights, resampling_rng, plan.ancestors);
  return plan;
}
}  // namespace bps
