#pragma once
/// `bps bench` figures for the chain summary (issue 12, point 7): the single-chain
/// EffectiveSampleSize of 4 parameters x 50,000 samples with the direct O(n M) autocovariance
/// sums it used before (M the lag where Geyer's sequence stops, up to n) against the FFT it
/// uses now (O(n log n), same figures), and the multi-chain DiagnoseParameter (rank-normalised
/// R-hat, bulk and tail ESS, MCSE) of the same draws as 4 chains of 12,500.

namespace bps::cli {

struct DiagnosticsBenchFigures {
  int samples = 0;     ///< per parameter (50,000)
  int parameters = 0;  ///< 4: AR(1) chains with rho = 0.5, 0.9, 0.99, 0.999
  double direct_seconds = 0.0;      ///< single-chain ESS of all parameters, direct sums
  double fft_seconds = 0.0;         ///< the same by FFT (today's EffectiveSampleSize)
  double slowest_direct_seconds = 0.0;  ///< the rho = 0.999 parameter alone, direct sums
  double slowest_fft_seconds = 0.0;     ///< the rho = 0.999 parameter alone, FFT
  double diagnose_seconds = 0.0;    ///< DiagnoseParameter of all parameters as 4 chains
  double largest_relative_difference = 0.0;  ///< max |ESS_fft / ESS_direct - 1| (rounding)
};

/// Best of `repeats` timed runs of about `seconds` each (the least disturbed on a shared machine).
DiagnosticsBenchFigures BenchDiagnostics(int repeats, double seconds);

/// Prints the figures as `bps bench` lines under the label `label` (e.g. "(g)").
void PrintDiagnosticsBench(const DiagnosticsBenchFigures& figures, const char* label);

}  // namespace bps::cli
