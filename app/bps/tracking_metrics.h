#pragma once
/// The tracking figures of a pantograph episode as the command line prints them; the figures
/// themselves are core/metrics/tracking.h (ComputeTracking), shared with `bps hw tune`.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "metrics/tracking.h"
#include "rollout/episode.h"
#include "rollout/plant.h"

namespace bps::cli {

/// What the experiment's plant tracks, when it follows a planar path (PlantTask::tracking).
std::optional<PlanarTracking> TrackingOf(const Experiment& experiment);

/// Prints "tracking: RMSE x ... mm, y ... mm; IAE x ... mm s, y ... mm s".
void PrintTracking(std::FILE* out, const TrackingMetrics& metrics);

}  // namespace bps::cli
