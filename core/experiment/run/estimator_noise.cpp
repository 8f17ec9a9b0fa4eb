#include "experiment/run/estimator_noise.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <vector>

#include "experiment/run/pmmh_run.h"
#include "experiment/run/report_text.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "rollout/random.h"

namespace bps {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// "estnoise" in ASCII: the estimates' stream differs from SplitMix64(seed) itself, which the
// chains' seeding scheme might one day use.
constexpr std::uint64_t kNoiseStreamTag = 0x657374206e6f6973ULL;

nlohmann::json NumberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string Advice(const EstimatorNoise& noise) {
  using internal::Format;
  if (noise.finite < noise.repeats) {
    return Format("%d of %d estimates were not finite (a policy that fails every particle "
                  "gives log J_hat = -inf), so the variance is infinite and no number of "
                  "particles mends it: improve the start (initial_theta) or lower kappa",
                  noise.repeats - noise.finite, noise.repeats);
  }
  const int suggested = *noise.suggested_particles;
  if (noise.log_j_hat_variance < kEfficientLogJVariance) {
    std::string advice = Format("N = %d is fine: below %.0f, where pseudo-marginal MH is "
                                "efficient (about 1 to 2, Doucet et al. 2015)",
                                noise.particles, kEfficientLogJVariance);
    if (2 * suggested <= noise.particles) {
      advice += Format("; N = %d would give ~%.1f at less cost", suggested, kTargetLogJVariance);
    }
    return advice;
  }
  if (noise.log_j_hat_variance > kOutlierLogJVariance) {
    // log J_hat = kappa R at N = 1, so its variance is kappa^2 Var(R): exact there, about so
    // for N > 1.
    const double kappa = noise.kappa * std::sqrt(kTargetLogJVariance / noise.log_j_hat_variance);
    return Format("far beyond what particles mend (the 1/N rule, Berard et al. 2014, would ask "
                  "N = %d): failing episodes or a kappa too large for this policy make the "
                  "spread; improve the start (initial_theta) or lower kappa (the variance goes "
                  "about as kappa^2: kappa = %.3g would give ~%.1f)",
                  suggested, kappa, kTargetLogJVariance);
  }
  return Format("use N = %d particles to bring it to ~%.1f (it scales about as 1/N, Berard et "
                "al. 2014); above %.0f the chain sticks",
                suggested, kTargetLogJVariance, kEfficientLogJVariance);
}

// The rhos the correlated figure tries besides the run's own.
const double kCandidateRhos[] = {0.9, 0.99, 0.999};

std::string CorrelatedAdvice(const EstimatorNoise& noise) {
  using internal::Format;
  if (noise.correlated.empty()) return "";
  if (!noise.suggested_rho) {
    return Format("; no rho up to %g brings the log-ratio's variance to %.0f",
                  noise.correlated.back().rho, kTargetLogRatioVariance);
  }
  if (noise.run_rho > 0.0 && *noise.suggested_rho <= noise.run_rho) {
    return Format("; rho = %g is enough for the correlated sampler (log-ratio variance <= %.0f)",
                  noise.run_rho, kTargetLogRatioVariance);
  }
  return Format("; rho = %g would bring the log-ratio's variance to <= %.0f (correlated "
                "pseudo-marginal MH, \"rho\")",
                *noise.suggested_rho, kTargetLogRatioVariance);
}

double SampleVariance(const std::vector<double>& values) {
  double mean = 0.0;
  for (const double value : values) {
    if (!std::isfinite(value)) return kInfinity;
    mean += value;
  }
  mean /= static_cast<double>(values.size());
  double squares = 0.0;
  for (const double value : values) squares += (value - mean) * (value - mean);
  return squares / static_cast<double>(values.size() - 1);
}

}  // namespace

void MeasureCorrelatedNoise(ParticleFilter& filter, const Eigen::VectorXd& theta,
                            const std::vector<double>& rhos, int repeats, std::uint64_t seed,
                            EstimatorNoise* noise) {
  const int dimension = filter.noise_dimension();
  if (dimension < 0 || repeats < 2) {
    throw std::invalid_argument("MeasureCorrelatedNoise: a filter taking given normals and "
                                "repeats >= 2 are needed");
  }
  Rng rng(seed);
  std::vector<double> u(dimension), moved(dimension);
  std::vector<std::vector<double>> ratios(rhos.size(), std::vector<double>(repeats));
  for (int r = 0; r < repeats; ++r) {
    for (double& value : u) value = StandardNormal(rng);
    const double at_u = filter.EstimateLogJ(theta.data(), u.data());
    for (std::size_t k = 0; k < rhos.size(); ++k) {
      const double innovation = std::sqrt(1.0 - rhos[k] * rhos[k]);
      for (int i = 0; i < dimension; ++i) {
        moved[i] = rhos[k] * u[i] + innovation * StandardNormal(rng);
      }
      // -inf - -inf is NaN: both failing is no information, and counts as not finite.
      ratios[k][r] = filter.EstimateLogJ(theta.data(), moved.data()) - at_u;
    }
  }
  noise->correlated.clear();
  noise->suggested_rho.reset();
  for (std::size_t k = 0; k < rhos.size(); ++k) {
    const double variance = SampleVariance(ratios[k]);
    noise->correlated.push_back({rhos[k], variance});
    if (!noise->suggested_rho && variance <= kTargetLogRatioVariance) {
      noise->suggested_rho = rhos[k];
    }
  }
  noise->advice += CorrelatedAdvice(*noise);
}

double EstimatorNoise::MonteCarloSd() const {
  if (!std::isfinite(log_j_hat_variance) || repeats < 2) return kNaN;
  return log_j_hat_variance * std::sqrt(2.0 / (repeats - 1));
}

std::uint64_t EstimatorNoiseSeed(std::uint64_t seed) {
  return SplitMix64(SplitMix64(seed) ^ kNoiseStreamTag);
}

int SuggestedParticles(int particles, double variance) {
  const double suggested = std::ceil(static_cast<double>(particles) * variance /
                                     kTargetLogJVariance);
  if (!(suggested >= 1.0)) return 1;
  const double most = static_cast<double>(std::numeric_limits<int>::max());
  return suggested >= most ? std::numeric_limits<int>::max() : static_cast<int>(suggested);
}

EstimatorNoise SummarizeEstimates(const std::vector<double>& estimates, int particles,
                                  double kappa, const Eigen::VectorXd& theta) {
  const int repeats = static_cast<int>(estimates.size());
  if (repeats < 2) {
    throw std::invalid_argument("estimator noise: at least 2 estimates are needed, got " +
                                std::to_string(repeats));
  }
  EstimatorNoise noise;
  noise.measured = true;
  noise.at = theta;
  noise.repeats = repeats;
  noise.particles = particles;
  noise.kappa = kappa;
  double sum = 0.0;
  for (const double estimate : estimates) {
    if (!std::isfinite(estimate)) continue;
    ++noise.finite;
    sum += estimate;
  }
  noise.log_j_hat_mean = noise.finite > 0 ? sum / noise.finite : kNaN;
  if (noise.finite < repeats) {
    noise.log_j_hat_variance = kInfinity;
  } else {
    // Two passes (mean, then squared deviations): no cancellation for estimates near -1e8.
    double squares = 0.0;
    for (const double estimate : estimates) {
      squares += (estimate - noise.log_j_hat_mean) * (estimate - noise.log_j_hat_mean);
    }
    noise.log_j_hat_variance = squares / (repeats - 1);
    noise.suggested_particles = SuggestedParticles(particles, noise.log_j_hat_variance);
  }
  noise.advice = Advice(noise);
  return noise;
}

EstimatorNoise MeasureEstimatorNoise(ParticleFilter& filter, double kappa,
                                     const Eigen::VectorXd& theta, int repeats,
                                     std::uint64_t seed) {
  if (repeats < 2) {
    throw std::invalid_argument("MeasureEstimatorNoise: repeats must be >= 2, got " +
                                std::to_string(repeats));
  }
  Rng rng(seed);
  std::vector<double> estimates(static_cast<std::size_t>(repeats));
  for (double& estimate : estimates) estimate = filter.EstimateLogJ(theta.data(), rng);
  return SummarizeEstimates(estimates, filter.options().particles, kappa, theta);
}

EstimatorNoise EstimatorNoiseNotMeasured(int particles, double kappa,
                                         const Eigen::VectorXd& theta) {
  EstimatorNoise noise;
  noise.at = theta;
  noise.particles = particles;
  noise.kappa = kappa;
  noise.log_j_hat_mean = kNaN;
  noise.log_j_hat_variance = kNaN;
  noise.advice = "not measured on hardware: each estimate would drive the robot through " +
                 std::to_string(kEstimatorNoiseRepeats) + " more episodes";
  return noise;
}

EstimatorNoise EstimatorNoiseOfRun(const ExperimentModel& model, const Eigen::VectorXd& theta,
                                   std::uint64_t seed, int repeats) {
  const Experiment& experiment = model.experiment();
  if (!experiment.algorithm.Holds<PmmhSpec>()) {
    throw ExperimentError("algorithm.type", "'" + experiment.algorithm.type() + "' is not pmmh");
  }
  const PmmhSpec& spec = experiment.algorithm.As<PmmhSpec>();
  const int dimension = model.policy().parameter_dim();
  if (theta.size() != dimension) {
    throw std::invalid_argument("EstimatorNoiseOfRun: theta has " + std::to_string(theta.size()) +
                                " entries, the policy " + std::to_string(dimension));
  }
  EpisodeSource& source = model.episode_source();
  if (source.simulated_model() == nullptr) {
    return EstimatorNoiseNotMeasured(spec.filter.particles, experiment.kappa, theta);
  }
  // The run's estimator exactly as pmmh_run.cpp builds it for a chain, with its own workspace.
  ParticleFilter filter(source, experiment.kappa, spec.filter);
  EstimatorNoise noise =
      MeasureEstimatorNoise(filter, experiment.kappa, theta, repeats, EstimatorNoiseSeed(seed));
  noise.run_rho = spec.rho;
  // The correlated figure where it matters: a correlated run, or noise a correlated chain
  // would tame; the draws continue from a stream of their own (seed + 1 of the noise stream).
  const bool noisy = !(noise.log_j_hat_variance < kEfficientLogJVariance);
  if (filter.noise_dimension() >= 0 && (spec.rho > 0.0 || noisy)) {
    std::vector<double> rhos(std::begin(kCandidateRhos), std::end(kCandidateRhos));
    if (spec.rho > 0.0) rhos.push_back(spec.rho);
    std::sort(rhos.begin(), rhos.end());
    rhos.erase(std::unique(rhos.begin(), rhos.end()), rhos.end());
    MeasureCorrelatedNoise(filter, theta, rhos, repeats, SplitMix64(EstimatorNoiseSeed(seed)),
                           &noise);
  }
  return noise;
}

namespace {

nlohmann::json CorrelatedJson(const EstimatorNoise& noise) {
  if (noise.correlated.empty()) return nullptr;
  nlohmann::json variances = nlohmann::json::array();
  for (const CorrelatedNoise& entry : noise.correlated) {
    variances.push_back({{"rho", entry.rho}, {"variance", NumberOrNull(entry.log_ratio_variance)}});
  }
  return {{"run_rho", noise.run_rho},
          {"log_ratio_variance", variances},
          {"suggested_rho",
           noise.suggested_rho ? nlohmann::json(*noise.suggested_rho) : nlohmann::json(nullptr)}};
}

}  // namespace

nlohmann::json EstimatorNoiseJson(const EstimatorNoise& noise) {
  const std::vector<double> at = internal::ToStdVector(noise.at);
  if (!noise.measured) {
    return {{"measured", false},
            {"at", at},
            {"particles", noise.particles},
            {"kappa", noise.kappa},
            {"advice", noise.advice}};
  }
  return {{"measured", true},
          {"at", at},
          {"repeats", noise.repeats},
          {"finite", noise.finite},
          {"particles", noise.particles},
          {"kappa", noise.kappa},
          {"log_j_hat_mean", NumberOrNull(noise.log_j_hat_mean)},
          {"log_j_hat_variance", NumberOrNull(noise.log_j_hat_variance)},
          {"monte_carlo_sd", NumberOrNull(noise.MonteCarloSd())},
          {"suggested_particles", noise.suggested_particles
                                      ? nlohmann::json(*noise.suggested_particles)
                                      : nlohmann::json(nullptr)},
          {"advice", noise.advice},
          {"correlated", CorrelatedJson(noise)}};
}

std::string EstimatorNoiseReportLine(const EstimatorNoise& noise) {
  using internal::Format;
  const char* const prefix = "estimator noise at the point estimate: ";
  if (!noise.measured) return prefix + noise.advice + "\n";
  std::string figure;
  if (std::isfinite(noise.log_j_hat_variance)) {
    figure = Format("Var(log J_hat) = %.3g +- %.2g", noise.log_j_hat_variance,
                    noise.MonteCarloSd());
  } else {
    figure = "Var(log J_hat) infinite";
  }
  std::string correlated;
  for (const CorrelatedNoise& entry : noise.correlated) {
    correlated += Format("%s rho %g: %.3g", correlated.empty() ? "" : ",", entry.rho,
                         entry.log_ratio_variance);
  }
  if (!correlated.empty()) correlated = "; Var(log-ratio) of a correlated move at" + correlated;
  return prefix + figure +
         Format(" over %d estimates with N = %d", noise.repeats, noise.particles) + correlated +
         ": " + noise.advice + "\n";
}

}  // namespace bps
