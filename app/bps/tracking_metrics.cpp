#include "tracking_metrics.h"

#include <cmath>

namespace bps::cli {

namespace {

constexpr double kMillimetresPerMetre = 1000.0;

}  // namespace

std::optional<PlanarTracking> TrackingOf(const Experiment& experiment) {
  return ExperimentModel(experiment).plant().task().tracking;
}

TrackingMetrics ComputeTracking(const Trajectory& trajectory, const PlanarTracking& tracking) {
  TrackingMetrics metrics;
  const int x = tracking.error_x;
  const int y = tracking.error_y;
  const int steps = trajectory.steps();
  metrics.steps = steps;
  if (x < 0 || y < 0 || x >= trajectory.state_dim || y >= trajectory.state_dim || steps == 0) {
    metrics.rmse_x_mm = metrics.rmse_y_mm = metrics.rmse_mm = NAN;
    metrics.iae_x_mm_s = metrics.iae_y_mm_s = NAN;
    return metrics;
  }
  const int ds = trajectory.state_dim;
  double square_x = 0.0, square_y = 0.0, abs_x = 0.0, abs_y = 0.0;
  for (int t = 0; t < steps; ++t) {
    const double e_x = trajectory.states[t * ds + x];
    const double e_y = trajectory.states[t * ds + y];
    square_x += e_x * e_x;
    square_y += e_y * e_y;
    abs_x += std::abs(e_x);
    abs_y += std::abs(e_y);
  }
  const double dt = trajectory.dt;
  metrics.rmse_x_mm = kMillimetresPerMetre * std::sqrt(square_x / steps);
  metrics.rmse_y_mm = kMillimetresPerMetre * std::sqrt(square_y / steps);
  metrics.rmse_mm = kMillimetresPerMetre * std::sqrt((square_x + square_y) / steps);
  metrics.iae_x_mm_s = kMillimetresPerMetre * abs_x * dt;
  metrics.iae_y_mm_s = kMillimetresPerMetre * abs_y * dt;
  return metrics;
}

void PrintTracking(std::FILE* out, const TrackingMetrics& m) {
  std::fprintf(out,
               "tracking (mm): RMSE x %.6g, y %.6g, |e| %.6g; IAE = sum |e| dt (mm s): x %.6g, "
               "y %.6g (%d steps)\n",
               m.rmse_x_mm, m.rmse_y_mm, m.rmse_mm, m.iae_x_mm_s, m.iae_y_mm_s, m.steps);
}

}  // namespace bps::cli
