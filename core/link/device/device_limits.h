#pragma once
/// The device's own limits, checked every tick in the motor states whatever the host sends
/// (device_core.h): the measured joints must be finite, the end effector (forward kinematics of
/// the measured q) inside the workspace box of DeviceLimits, and the linkage away from its
/// singularities; every torque written is within +-torque_limit.

#include <Eigen/Core>

#include "link/device/device_hal.h"
#include "link/protocol/messages.h"
#include "plants/pantograph/five_bar_kinematics.h"

namespace bps::link {

/// kNone when the reading is safe to act on; otherwise the fault: kSensor for a non-finite
/// angle or rate, kWorkspace when the end effector is outside the box (or out of reach: FK
/// fails), kSingularity when FiveBarConditionSine < singularity_margin. *x gets the end
/// effector (m; NaN when FK fails or the reading is not finite).
FaultCause CheckReading(const FiveBarGeometry& geometry, double singularity_margin,
                        const DeviceLimits& limits, const EncoderReading& reading,
                        Eigen::Vector2d* x);

/// tau clamped to [-limit, limit] per joint; *saturated is set when a component was clamped. A
/// non-finite component gives 0 (never written to a motor) and also sets *saturated.
Eigen::Vector2d LimitTorque(const Eigen::Vector2d& tau, double limit, bool* saturated);

}  // namespace bps::link
