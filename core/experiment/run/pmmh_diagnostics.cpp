#include "experiment/run/pmmh_diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bps {

namespace {

nlohmann::json NumberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

RunDiagnostics DiagnoseRun(const std::vector<std::unique_ptr<MetropolisHastings>>& samplers,
                           int burn_in, const std::vector<std::string>& names) {
  RunDiagnostics result;
  result.chains = static_cast<int>(samplers.size());
  if (samplers.empty()) return result;
  const int rows = static_cast<int>(samplers.front()->samples().size());
  const int first = std::max(0, std::min(burn_in, rows));
  result.draws_per_chain = rows - first;
  const int d = samplers.front()->options().dimension();
  std::vector<std::string> high_rhat, low_ess;
  for (int k = 0; k < d; ++k) {
    ChainDraws draws;
    for (const std::unique_ptr<MetropolisHastings>& sampler : samplers) {
      const std::vector<ChainSample>& samples = sampler->samples();
      std::vector<double> chain;
      chain.reserve(static_cast<std::size_t>(rows - first));
      for (int i = first; i < static_cast<int>(samples.size()); ++i) {
        chain.push_back(samples[i].theta[k]);
      }
      draws.push_back(std::move(chain));
    }
    const ParameterDiagnostics parameter = DiagnoseParameter(draws);
    result.parameters.push_back(parameter);
    const std::string name =
        k < static_cast<int>(names.size()) ? names[k] : std::to_string(k + 1);
    // A NaN R-hat (constant draws) says nothing mixed either: it is flagged as well.
    if (!(parameter.rhat <= kRhatWarning)) high_rhat.push_back(name);
    if (!(parameter.ess_bulk >= kBulkEssPerChainWarning * result.chains)) low_ess.push_back(name);
  }
  char text[160];
  if (!high_rhat.empty()) {
    std::snprintf(text, sizeof text, "R-hat > %.2f (or undefined) for ", kRhatWarning);
    result.warnings.push_back(text + Join(high_rhat) + ": the chains have not mixed");
  }
  if (!low_ess.empty()) {
    std::snprintf(text, sizeof text, "bulk ESS < %.0f per chain for ", kBulkEssPerChainWarning);
    result.warnings.push_back(text + Join(low_ess) +
                              ": too few effective draws to trust R-hat and the MCSE");
  }
  return result;
}

nlohmann::json DiagnosticsJson(const RunDiagnostics& diagnostics,
                               const std::vector<std::string>& names) {
  nlohmann::json parameters = nlohmann::json::array();
  for (std::size_t k = 0; k < diagnostics.parameters.size(); ++k) {
    const ParameterDiagnostics& p = diagnostics.parameters[k];
    parameters.push_back({{"name", k < names.size() ? names[k] : std::to_string(k + 1)},
                          {"rhat", NumberOrNull(p.rhat)},
                          {"ess_bulk", NumberOrNull(p.ess_bulk)},
                          {"ess_tail", NumberOrNull(p.ess_tail)},
                          {"mcse_mean", NumberOrNull(p.mcse_mean)}});
  }
  return {{"chains", diagnostics.chains},
          {"draws_per_chain", diagnostics.draws_per_chain},
          {"method", "rank-normalised split R-hat, bulk and tail ESS (Vehtari et al. 2021)"},
          {"parameters", parameters},
          {"warnings", diagnostics.warnings}};
}

std::string DiagnosticsReport(const RunDiagnostics& diagnostics,
                              const std::vector<std::string>& names) {
  std::string report = "convergence (rank-normalised split R-hat, bulk and tail ESS):\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %-14s %10s %10s %10s %14s\n", "parameter", "R-hat",
                "bulk ESS", "tail ESS", "MCSE(mean)");
  report += line;
  for (std::size_t k = 0; k < diagnostics.parameters.size(); ++k) {
    const ParameterDiagnostics& p = diagnostics.parameters[k];
    const std::string name = k < names.size() ? names[k] : std::to_string(k + 1);
    std::snprintf(line, sizeof line, "  %-14s %10.4f %10.1f %10.1f %14.6g\n", name.c_str(),
                  p.rhat, p.ess_bulk, p.ess_tail, p.mcse_mean);
    report += line;
  }
  for (const std::string& warning : diagnostics.warnings) report += "warning: " + warning + "\n";
  return report;
}

std::vector<std::string> PmmhDiagnostics::AllWarnings() const {
  std::vector<std::string> warnings = convergence.warnings;
  for (const AcceptanceHistory& history : acceptance) {
    const std::string warning = StuckChainWarning(history);
    if (!warning.empty()) warnings.push_back(warning);
  }
  return warnings;
}

PmmhDiagnostics DiagnosePmmhRun(const ExperimentModel& model,
                                const std::vector<std::unique_ptr<MetropolisHastings>>& samplers,
                                int burn_in, const std::vector<std::string>& names,
                                const Eigen::VectorXd& point_estimate, std::uint64_t seed) {
  PmmhDiagnostics diagnostics;
  diagnostics.convergence = DiagnoseRun(samplers, burn_in, names);
  for (const std::unique_ptr<MetropolisHastings>& sampler : samplers) {
    diagnostics.acceptance.push_back(AcceptanceOverTime(sampler->samples(), sampler->chain()));
  }
  diagnostics.estimator_noise = EstimatorNoiseOfRun(model, point_estimate, seed);
  return diagnostics;
}

std::string PmmhDiagnosticsReport(const PmmhDiagnostics& diagnostics,
                                  const std::vector<std::string>& names) {
  std::string report = DiagnosticsReport(diagnostics.convergence, names);
  for (const AcceptanceHistory& history : diagnostics.acceptance) {
    report += AcceptanceHistoryLine(history);
  }
  for (const AcceptanceHistory& history : diagnostics.acceptance) {
    const std::string warning = StuckChainWarning(history);
    if (!warning.empty()) report += "warning: " + warning + "\n";
  }
  return report + EstimatorNoiseReportLine(diagnostics.estimator_noise);
}

}  // namespace bps
