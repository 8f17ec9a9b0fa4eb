#pragma once
/// Convergence diagnostics of a PMMH run's chains for summary.json and `bps run`'s report
/// (issue 12, point 3): per parameter the rank-normalised split R-hat, bulk and tail ESS and the
/// MCSE of the mean (samplers/diagnostics/convergence.h) over the same window as the posterior
/// table (each chain's rows [burn_in, end)), and the usual warnings: R-hat > 1.01 and bulk ESS
/// below 100 per chain (Vehtari et al. 2021).
///
/// PmmhDiagnostics bundles those with each chain's acceptance over time (acceptance_history.h)
/// and the estimator's noise at the point estimate (estimator_noise.h): everything the summary
/// and the report say about a finished run beyond its posterior table, computed once per run
/// (DiagnosePmmhRun) and then turned into both.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "experiment/experiment.h"
#include "experiment/run/acceptance_history.h"
#include "experiment/run/estimator_noise.h"
#include "samplers/diagnostics/convergence.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

inline constexpr double kRhatWarning = 1.01;
inline constexpr double kBulkEssPerChainWarning = 100.0;

struct RunDiagnostics {
  int chains = 0;
  int draws_per_chain = 0;  ///< rows [burn_in, end) of each chain
  std::vector<ParameterDiagnostics> parameters;
  std::vector<std::string> warnings;  ///< "R-hat > 1.01 for k_phi, k_p", ...; empty: none
};

/// Diagnostics of `samplers`' rows [burn_in, end), one entry per parameter in `names`' order.
RunDiagnostics DiagnoseRun(const std::vector<std::unique_ptr<MetropolisHastings>>& samplers,
                           int burn_in, const std::vector<std::string>& names);

/// {"chains", "draws_per_chain", "parameters": [{"name", "rhat", "ess_bulk", "ess_tail",
/// "mcse_mean"}...], "warnings": [...]} (NaN as null).
nlohmann::json DiagnosticsJson(const RunDiagnostics& diagnostics,
                               const std::vector<std::string>& names);

/// The report's table and its warning lines.
std::string DiagnosticsReport(const RunDiagnostics& diagnostics,
                              const std::vector<std::string>& names);

struct PmmhDiagnostics {
  RunDiagnostics convergence;
  std::vector<AcceptanceHistory> acceptance;  ///< one per chain, in chain order
  EstimatorNoise estimator_noise;
  /// The convergence warnings, then one per stuck chain (StuckChainWarning): summary.json's
  /// "diagnostics"."warnings".
  std::vector<std::string> AllWarnings() const;
};

/// DiagnoseRun over rows [burn_in, end), AcceptanceOverTime of every chain, and
/// EstimatorNoiseOfRun(model, point_estimate, seed): `seed` is the run's base seed.
PmmhDiagnostics DiagnosePmmhRun(const ExperimentModel& model,
                                const std::vector<std::unique_ptr<MetropolisHastings>>& samplers,
                                int burn_in, const std::vector<std::string>& names,
                                const Eigen::VectorXd& point_estimate, std::uint64_t seed);

/// The report's lines after the posterior table: DiagnosticsReport, one acceptance-over-time
/// line per chain, a warning per stuck chain, and the estimator-noise line.
std::string PmmhDiagnosticsReport(const PmmhDiagnostics& diagnostics,
                                  const std::vector<std::string>& names);

}  // namespace bps
