#pragma once
/// The run's convergence diagnostics as the workbench shows them (issue 12, point 4): per
/// parameter bps::DiagnoseParameter of the post-burn-in draws of every chain, and each chain's
/// autocorrelation up to kMaxLag (or a quarter of its draws). Pure computation, no Qt: the
/// DiagnosticsRefresh runs it on a thread of its own.

#include <string>
#include <vector>

#include "chain_rows.h"
#include "samplers/diagnostics/convergence.h"

namespace bps::workbench {

/// Stan's and ArviZ's thresholds (Vehtari et al. 2021): R-hat above this has not mixed...
inline constexpr double kRhatWarning = 1.01;
/// ... and a bulk ESS below this many draws per chain is too few to trust R-hat or the MCSE.
inline constexpr double kEssPerChainWarning = 100.0;
/// The autocorrelation's largest lag (fewer when a chain has fewer than 4 x kMaxLag draws).
inline constexpr int kMaxLag = 100;

struct RunDiagnostics {
  int chains = 0;           ///< chains with post-burn-in draws
  int draws_per_chain = 0;  ///< post-burn-in draws of each (cut to the shortest chain)
  int burn_in = 0;          ///< the first iteration counted
  int rows = 0;             ///< the run's rows when computed
  std::vector<bps::ParameterDiagnostics> parameters;  ///< one per parameter, in order
  /// autocorrelation[k][c][lag], lag 0..max_lag: parameter k, chain c.
  std::vector<std::vector<std::vector<double>>> autocorrelation;
  double seconds = 0.0;     ///< wall time of the computation (for the status line)
};

/// R-hat above kRhatWarning, or NaN with enough draws to have one (a diverged chain).
bool RhatWarns(const bps::ParameterDiagnostics& d);
/// Bulk ESS below kEssPerChainWarning x chains.
bool EssWarns(const bps::ParameterDiagnostics& d, int chains);

/// The lags the autocorrelation goes to for chains of `draws` draws: min(kMaxLag, draws / 4).
int AutocorrelationLags(int draws);

/// Diagnostics of the draws of every chain from iteration `burn_in` on (PostBurnInDraws).
RunDiagnostics ComputeRunDiagnostics(const ChainColumns& chains, int burn_in);

}  // namespace bps::workbench
