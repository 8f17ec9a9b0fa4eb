#pragma once
/// The single-chain ESS as chain_summary.cpp computed it before issue 12: Geyer's initial
/// monotone sequence over autocovariances summed directly lag by lag, O(n^2) in the worst case.
/// Kept as the reference the FFT version (convergence.h's EffectiveSampleSize) is tested
/// against and timed against in `bps bench` (g); not used by any run.

#include <vector>

namespace bps {

double DirectEffectiveSampleSize(const std::vector<double>& chain);

}  // namespace bps
