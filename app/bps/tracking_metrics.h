#pragma once
/// Tracking figures of a pantograph episode (SPEC.md 5; thesis table 5.5 and 6.3), from the
/// error states e_x, e_y (reference - actual, m) of the trajectory, reported in mm:
///   RMSE_x = sqrt(mean_t e_x,t^2) (mm), likewise y, and RMSE = sqrt(mean_t |e_t|^2) (mm);
///   IAE_x = sum_t |e_x,t| dt (mm s), likewise y.
/// The thesis prints its IAE "0.2457 mm": a mm s figure of a 5 s run (or a mean); both the IAE
/// and the RMSE are shown beside it.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "rollout/episode.h"
#include "rollout/plant.h"

namespace bps::cli {

struct TrackingMetrics {
  double rmse_x_mm = 0.0;
  double rmse_y_mm = 0.0;
  double rmse_mm = 0.0;     ///< of the Euclidean error
  double iae_x_mm_s = 0.0;
  double iae_y_mm_s = 0.0;
  int steps = 0;
};

/// What the experiment's plant tracks, when it follows a planar path (PlantTask::tracking).
std::optional<PlanarTracking> TrackingOf(const Experiment& experiment);

/// The figures over the trajectory's steps, from the error states the plant's task names
/// (PlanarTracking::error_x, error_y; NaN figures when they are out of range).
TrackingMetrics ComputeTracking(const Trajectory& trajectory, const PlanarTracking& tracking);

/// Prints "tracking: RMSE x ... mm, y ... mm; IAE x ... mm s, y ... mm s".
void PrintTracking(std::FILE* out, const TrackingMetrics& metrics);

}  // namespace bps::cli
