#pragma once
/// Convergence diagnostics of a PMMH run's chains for summary.json and `bps run`'s report
/// (issue 12, point 3): per parameter the rank-normalised split R-hat, bulk and tail ESS and the
/// MCSE of the mean (samplers/diagnostics/convergence.h) over the same window as the posterior
/// table (each chain's rows [burn_in, end)), and the usual warnings: R-hat > 1.01 and bulk ESS
/// below 100 per chain (Vehtari et al. 2021).

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

}  // namespace bps
