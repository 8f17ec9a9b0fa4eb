#pragma once
/// The statistics of a comparison over its K runs: mean and sample sd of a figure, the
/// learning curves' mean +- sd per iteration (x in iterations and in rollouts, the thesis'
/// measure of equal computational load), and the iteration at which a curve settled.

#include <limits>
#include <vector>

namespace bps {

struct MeanSd {
  double mean = std::numeric_limits<double>::quiet_NaN();  ///< NaN for no values
  /// Sample sd (n - 1); NaN for fewer than two values.
  double sd = std::numeric_limits<double>::quiet_NaN();
  int count = 0;            ///< values given
  int excluded = 0;         ///< non-finite values left out (FiniteMoments only)
  int finite() const { return count - excluded; }
};

/// Mean and sample sd of every value (NaN propagates).
MeanSd Moments(const std::vector<double>& values);
/// The same over the finite values only: a test run that diverged has no meaningful IAE, and
/// one such run must not hide the others' figures; `excluded` counts the others.
MeanSd FiniteMoments(const std::vector<double>& values);

/// One point of a mean learning curve.
struct CurvePoint {
  long long iteration = 0;  ///< PMMH 0..K (0 the initial state), the others 1..K
  /// Episodes simulated up to and including this iteration: PMMH's iteration 0 already ran
  /// one estimate (N rollouts), a gradient iteration k has run k batches.
  long long rollouts = 0;
  double mean = 0.0;
  double sd = 0.0;  ///< n - 1; NaN for one run
};

/// Mean +- sd over `curves` (the runs' curves of one experiment, one value per iteration,
/// the first at `first_iteration`) up to the shortest curve's length.
std::vector<CurvePoint> CurveStatistics(const std::vector<const std::vector<double>*>& curves,
                                        int first_iteration, int rollouts_per_iteration);

/// The first iteration whose curve value has covered 90% of the way from the first value to
/// the mean of the last quarter (max(1, n / 4) values), rising or falling; the last iteration
/// if none did; NaN for an empty curve. A convergence iteration for the report (PMMH's curve
/// is noisy, so a threshold on the curve itself would not do).
double SettledIteration(const std::vector<double>& curve, int first_iteration);

}  // namespace bps
