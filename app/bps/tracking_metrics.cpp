#include "tracking_metrics.h"

namespace bps::cli {

std::optional<PlanarTracking> TrackingOf(const Experiment& experiment) {
  return ExperimentModel(experiment).plant().task().tracking;
}

void PrintTracking(std::FILE* out, const TrackingMetrics& m) {
  std::fprintf(out,
               "tracking (mm): RMSE x %.6g, y %.6g, |e| %.6g; IAE = sum |e| dt (mm s): x %.6g, "
               "y %.6g (%d steps)\n",
               m.rmse_x_mm, m.rmse_y_mm, m.rmse_mm, m.iae_x_mm_s, m.iae_y_mm_s, m.steps);
}

}  // namespace bps::cli
