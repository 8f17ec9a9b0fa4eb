#pragma once
/// Tracking figures of a pantograph episode (SPEC.md 5; thesis tables 5.5 and 6.3), from the
/// error states e_x, e_y (reference - actual, m) of a trajectory, reported in mm:
///   RMSE_x = sqrt(mean_t e_x,t^2) (mm), likewise y, and RMSE = sqrt(mean_t (e_x,t^2 + e_y,t^2))
///   (mm, the Euclidean error's: thesis chapter 6's 4.88 mm);
///   IAE_x = sum_t |e_x,t| dt (mm s), likewise y.
/// The same figures for a simulated episode (`bps simulate`, `bps compare`) and for a test run
/// on the device (`bps hw tune`), whose Trajectory is recorded from its telemetry.

#include "rollout/episode.h"
#include "rollout/plant.h"

namespace bps {

struct TrackingMetrics {
  double rmse_x_mm = 0.0;
  double rmse_y_mm = 0.0;
  double rmse_mm = 0.0;  ///< of the Euclidean error
  double iae_x_mm_s = 0.0;
  double iae_y_mm_s = 0.0;
  int steps = 0;  ///< the steps the figures are over
};

/// The figures over the first `max_steps` steps of `trajectory` (all of them when max_steps
/// <= 0 or beyond its length), from the error states the task names (PlanarTracking::error_x,
/// error_y). NaN figures when those indices are out of range or there are no steps (then
/// steps is 0 or the trajectory's length, as it was). Pure.
TrackingMetrics ComputeTracking(const Trajectory& trajectory, const PlanarTracking& tracking,
                                int max_steps = 0);

}  // namespace bps
