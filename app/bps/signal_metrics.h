#pragma once
/// Integral absolute error of a time response (SPEC.md 5), per named signal.
///
/// IAE = sum_t |x_t| dt (s times the signal's unit), the thesis' eq. (5.14) with the reference
/// at zero. The thesis' IAE magnitudes (hundreds for 10 s runs at dt = 0.01) suggest it summed
/// |x_t| over steps without dt, so that sum is reported too.

#include <string>
#include <vector>

#include "rollout/episode.h"

namespace bps::cli {

struct SignalIae {
  std::string name;
  double iae = 0.0;          ///< sum_t |x_t| dt
  double step_sum = 0.0;     ///< sum_t |x_t|, without dt
};

/// One entry per state, then per action, in the trajectory's order.
std::vector<SignalIae> ComputeIae(const Trajectory& trajectory,
                                  const std::vector<std::string>& state_names,
                                  const std::vector<std::string>& action_names);

/// The sum of the named entries' IAE (e.g. "phi", "p", "a": the thesis' combined cart-pole
/// figure of table 5.3), named "phi+p+a"; entries not found are skipped.
SignalIae CombinedIae(const std::vector<SignalIae>& signals,
                      const std::vector<std::string>& names);

/// Largest |x_t| of state component `index` over the trajectory.
double MaxAbsState(const Trajectory& trajectory, int index);

}  // namespace bps::cli
