#include "metrics/tracking.h"

#include <cmath>
#include <limits>

namespace bps {

namespace {

constexpr double kMillimetresPerMetre = 1000.0;

}  // namespace

TrackingMetrics ComputeTracking(const Trajectory& trajectory, const PlanarTracking& tracking,
                                int max_steps) {
  TrackingMetrics metrics;
  const int x = tracking.error_x;
  const int y = tracking.error_y;
  const int ds = trajectory.state_dim;
  int steps = trajectory.steps();
  if (max_steps > 0 && max_steps < steps) steps = max_steps;
  metrics.steps = steps;
  const bool states_present =
      ds > 0 && static_cast<long long>(trajectory.states.size()) >= 1LL * steps * ds;
  if (x < 0 || y < 0 || x >= ds || y >= ds || steps == 0 || !states_present) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    metrics.rmse_x_mm = metrics.rmse_y_mm = metrics.rmse_mm = nan;
    metrics.iae_x_mm_s = metrics.iae_y_mm_s = nan;
    return metrics;
  }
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

}  // namespace bps
