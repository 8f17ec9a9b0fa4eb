#include "run_diagnostics.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace bps::workbench {

bool RhatWarns(const bps::ParameterDiagnostics& d) {
  return std::isnan(d.rhat) ? std::isfinite(d.sd) : d.rhat > kRhatWarning;
}

bool EssWarns(const bps::ParameterDiagnostics& d, int chains) {
  return !(d.ess_bulk >= kEssPerChainWarning * std::max(chains, 1));
}

int AutocorrelationLags(int draws) { return std::max(0, std::min(kMaxLag, draws / 4)); }

RunDiagnostics ComputeRunDiagnostics(const ChainColumns& chains, int burn_in) {
  const auto start = std::chrono::steady_clock::now();
  RunDiagnostics out;
  out.burn_in = burn_in;
  for (int r : chains.rows) out.rows += r;
  const auto parameters = chains.theta.size();
  out.parameters.reserve(parameters);
  out.autocorrelation.resize(parameters);
  for (std::size_t k = 0; k < parameters; ++k) {
    const bps::ChainDraws draws = PostBurnInDraws(chains, static_cast<int>(k), burn_in);
    if (k == 0) {
      out.chains = static_cast<int>(draws.size());
      out.draws_per_chain = draws.empty() ? 0 : static_cast<int>(draws.front().size());
    }
    out.parameters.push_back(bps::DiagnoseParameter(draws));
    const int lags = AutocorrelationLags(draws.empty() ? 0 : static_cast<int>(draws[0].size()));
    for (const std::vector<double>& chain : draws) {
      out.autocorrelation[k].push_back(bps::Autocorrelation(chain, lags));
    }
  }
  out.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace bps::workbench
