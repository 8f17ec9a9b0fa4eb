#pragma once
/// The noise of the run's estimator at the point estimate, for summary.json and `bps run`'s
/// report (issue 12, point 3): the sample variance of log J_hat over R independent estimates at
/// one theta, the quantity that decides how well pseudo-marginal MH mixes. It is efficient
/// when the variance is about 1 to 2 (Doucet, Pitt, Deligiannidis and Kohn 2015: sd about
/// 1.0-1.7; Sherlock, Thiery, Roberts and Rosenthal 2015); above that one overestimate holds
/// the chain for long, below it the particles cost more than they buy. The variance scales
/// about as 1/N (Berard, Del Moral and Doucet 2014), so N' = ceil(N var / 1.5) particles would
/// bring it to ~1.5.
///
/// R = 64 (kEstimatorNoiseRepeats): the sample variance's Monte Carlo sd is about
/// var sqrt(2 / (R - 1)) = 0.18 var for Gaussian log J_hat (more for heavier tails: 1.2-1.6
/// times that for the quadratic forms of the linear-Gaussian plant at N = 1), enough to
/// tell 0.5 from 1.5 from 5, and R estimates cost R / iterations of the run: 64 rollouts beside
/// the 5,001 of the default preset (1.3%). The estimates draw from a generator of their own,
/// seeded EstimatorNoiseSeed(seed), so they never reuse a chain's numbers and leave every
/// chain's output unchanged.
///
/// Not on a device (a source whose simulated_model() is null): the estimates would drive the
/// robot; the result then says "not measured on hardware".
///
/// The correlated sampler's figure (rho > 0, or a variance of log J_hat above 2, where it would
/// help): for the same R draws of u, the variance of the log-ratio log J_hat(theta, u') - log
/// J_hat(theta, u) for a Crank-Nicolson move u' = rho u + sqrt(1 - rho^2) eps at each of the
/// candidates 0.9, 0.99, 0.999 and the run's rho. That variance is what the acceptance of a
/// correlated chain pays for its noise (ordinary PMMH: 2 Var(log J_hat)); about 1 costs little
/// (a log-ratio ~ N(-1/2, 1) still accepts 2 Phi(-1/2) = 62% of the moves an exact ratio
/// would), so the advice names the smallest candidate whose variance is at most
/// kTargetLogRatioVariance (Deligiannidis, Doucet and Pitt 2018 and Tran et al. 2016 tune rho
/// to a log-ratio variance near 1 as well). Plants that cannot take given normals and device
/// runs have no such figure.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "experiment/experiment.h"
#include "filters/particle_filter.h"

namespace bps {

inline constexpr int kEstimatorNoiseRepeats = 64;        ///< R
inline constexpr double kTargetLogJVariance = 1.5;       ///< what N' aims at
inline constexpr double kEfficientLogJVariance = 2.0;    ///< below this N is fine
/// Above this (N' > ~670 N) particles are not the fix: the spread comes from failing episodes
/// far below the rest (a failure reward of -1e8) or a kappa too large for the policy (at
/// N = 1, Var(log J_hat) = kappa^2 Var(R)); the advice then says to improve the start or
/// lower kappa, with the kappa that would give ~1.5.
inline constexpr double kOutlierLogJVariance = 1000.0;
/// The correlated sampler's target for Var(log J_hat(theta, u') - log J_hat(theta, u)).
inline constexpr double kTargetLogRatioVariance = 1.0;

/// The log-ratio's variance at one rho.
struct CorrelatedNoise {
  double rho = 0.0;
  double log_ratio_variance = 0.0;  ///< sample variance over the R pairs; +inf if one is not finite
};

struct EstimatorNoise {
  bool measured = false;  ///< false on hardware
  Eigen::VectorXd at;     ///< theta of the estimates (the pooled point estimate)
  int repeats = 0;        ///< R
  int finite = 0;         ///< estimates that were finite
  int particles = 0;      ///< N of the run's filter
  double kappa = 1.0;     ///< the filter's inverse temperature
  double log_j_hat_mean = 0.0;  ///< the mean of the finite estimates (NaN if none)
  /// Sample variance (divisor R - 1) of log J_hat; +inf when any estimate was not finite (a
  /// policy failing every particle gives -inf), NaN when not measured.
  double log_j_hat_variance = 0.0;
  /// ceil(N var / 1.5), >= 1; none when the variance is not finite or not measured.
  std::optional<int> suggested_particles;
  std::string advice;  ///< one sentence: N is fine, use N', or what to do instead
  /// The correlated sampler's figures by increasing rho; empty when not measured (see above).
  std::vector<CorrelatedNoise> correlated;
  double run_rho = 0.0;  ///< the run's rho (0: ordinary PMMH)
  /// The smallest measured rho whose log-ratio variance is at most kTargetLogRatioVariance;
  /// none when none is (or nothing was measured).
  std::optional<double> suggested_rho;

  /// var sqrt(2 / (R - 1)), the Monte Carlo sd of the variance for Gaussian log J_hat; NaN
  /// when the variance is not finite.
  double MonteCarloSd() const;
};

/// The seed of the estimates' generator: SplitMix64 of SplitMix64(seed) xor a fixed word,
/// distinct from every chain's seed and start seed (pmmh_run.h) for any seed.
std::uint64_t EstimatorNoiseSeed(std::uint64_t seed);

/// N' = ceil(N var / 1.5), at least 1 and at most INT_MAX; `variance` finite and >= 0.
int SuggestedParticles(int particles, double variance);

/// The figures of R = estimates.size() (>= 2, else std::invalid_argument) estimates of
/// log J_hat at `theta` by a filter of `particles` at inverse temperature `kappa`: their
/// count of finite ones, mean, sample variance (+inf if any is not finite), the suggestion
/// and the advice.
EstimatorNoise SummarizeEstimates(const std::vector<double>& estimates, int particles,
                                  double kappa, const Eigen::VectorXd& theta);

/// R = `repeats` (>= 2) estimates of log J_hat at `theta` from `filter` (whose inverse
/// temperature is `kappa`, for the advice), with a generator seeded `seed`, then
/// SummarizeEstimates. A device filter's aborted
/// episode is not expected here (call it on simulated filters only): it propagates as
/// EpisodeAbortedError. `theta` must have the policy's size (EstimatorNoiseOfRun checks it).
/// Throws std::invalid_argument for repeats < 2.
EstimatorNoise MeasureEstimatorNoise(ParticleFilter& filter, double kappa,
                                     const Eigen::VectorXd& theta, int repeats,
                                     std::uint64_t seed);

/// Fills noise->correlated, suggested_rho and the advice's rho sentence: `repeats` draws of u
/// from a generator seeded `seed`, each estimated at u and at a move u' for each rho in `rhos`
/// (sorted, in (0, 1)). `filter` must take given normals (noise_dimension() >= 0).
void MeasureCorrelatedNoise(ParticleFilter& filter, const Eigen::VectorXd& theta,
                            const std::vector<double>& rhos, int repeats, std::uint64_t seed,
                            EstimatorNoise* noise);

/// The result that says "not measured on hardware", for a filter of `particles`.
EstimatorNoise EstimatorNoiseNotMeasured(int particles, double kappa,
                                         const Eigen::VectorXd& theta);

/// The run's estimator (the model's episode source, the experiment's kappa, the PMMH filter
/// options) measured at `theta` from EstimatorNoiseSeed(seed), where `seed` is the run's base
/// seed (the experiment's or the override); on a device, EstimatorNoiseNotMeasured. Throws
/// std::invalid_argument naming the sizes if theta's size is not the policy's, and
/// ExperimentError if the experiment is not PMMH.
EstimatorNoise EstimatorNoiseOfRun(const ExperimentModel& model, const Eigen::VectorXd& theta,
                                   std::uint64_t seed, int repeats = kEstimatorNoiseRepeats);

/// {"measured", "at", "repeats", "finite", "particles", "kappa", "log_j_hat_mean",
/// "log_j_hat_variance", "monte_carlo_sd", "suggested_particles", "advice", and when measured
/// "correlated": {"run_rho", "log_ratio_variance": [{"rho", "variance"}...],
/// "suggested_rho"}} with a non-finite
/// number (an infinite variance, an absent suggestion) as null; not measured: {"measured":
/// false, "at", "particles", "kappa", "advice"}.
nlohmann::json EstimatorNoiseJson(const EstimatorNoise& noise);

/// One line for the report, ending with '\n': the variance with its Monte Carlo sd, R and N,
/// and the advice.
std::string EstimatorNoiseReportLine(const EstimatorNoise& noise);

}  // namespace bps
