#include "link/device/device_limits.h"

#include <cmath>
#include <limits>

namespace bps::link {

FaultCause CheckReading(const FiveBarGeometry& geometry, double singularity_margin,
                        const DeviceLimits& limits, const EncoderReading& reading,
                        Eigen::Vector2d* x) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  *x = Eigen::Vector2d(kNaN, kNaN);
  if (!std::isfinite(reading.q1) || !std::isfinite(reading.q2) ||
      !std::isfinite(reading.q1_dot) || !std::isfinite(reading.q2_dot)) {
    return FaultCause::kSensor;
  }
  Eigen::Vector2d position;
  if (!FiveBarForwardKinematics(geometry, reading.q1, reading.q2, &position)) {
    return FaultCause::kWorkspace;
  }
  *x = position;
  // Written so that a NaN position fails the test.
  const bool inside = position.x() >= limits.workspace_x_min &&
                      position.x() <= limits.workspace_x_max &&
                      position.y() >= limits.workspace_y_min &&
                      position.y() <= limits.workspace_y_max;
  if (!inside) return FaultCause::kWorkspace;
  if (!(FiveBarConditionSine(geometry, reading.q1, reading.q2) >= singularity_margin)) {
    return FaultCause::kSingularity;
  }
  return FaultCause::kNone;
}

Eigen::Vector2d LimitTorque(const Eigen::Vector2d& tau, double limit, bool* saturated) {
  Eigen::Vector2d out;
  *saturated = false;
  for (int i = 0; i < 2; ++i) {
    const double value = tau[i];
    if (!std::isfinite(value)) {
      out[i] = 0.0;
      *saturated = true;
    } else if (value > limit) {
      out[i] = limit;
      *saturated = true;
    } else if (value < -limit) {
      out[i] = -limit;
      *saturated = true;
    } else {
      out[i] = value;
    }
  }
  return out;
}

}  // namespace bps::link
