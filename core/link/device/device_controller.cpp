#include "link/device/device_controller.h"

#include <cmath>
#include <limits>

namespace bps::link {

PantographParameters EpisodePlantParameters(const PantographParameters& device, ControlLaw law,
                                            const ReferenceParameters& reference) {
  PantographParameters p = device;
  p.control_law = law == ControlLaw::kPlainPd ? PantographControlLaw::kPlainPd
                                              : PantographControlLaw::kComputedTorque;
  p.reference_center_x = reference.center_x;
  p.reference_center_y = reference.center_y;
  p.reference_radius = reference.radius;
  p.reference_period = reference.period;
  p.reference_ramp_time = reference.ramp_time;
  p.reference_phase = reference.phase;
  // Saturate(x, +inf) is x: JointTorque gives the commanded torque.
  p.torque_limit = std::numeric_limits<double>::infinity();
  return p;
}

void EpisodeController::Start(const PantographParameters& device, const SetGains& gains,
                              const ReferenceParameters& reference, std::uint64_t noise_seed) {
  plant_ = PantographPlant(EpisodePlantParameters(device, gains.law, reference));
  gains_ = gains;
  rng_.seed(noise_seed);
}

Eigen::Vector2d EpisodeController::Command(const EncoderReading& reading, std::uint32_t tick,
                                           Eigen::Vector2d* action) {
  double s[PantographPlant::kStateDim];
  const double t = static_cast<double>(tick - 1) * plant_.dt();
  plant_.MakeState(reading.q1, reading.q2, reading.q1_dot, reading.q2_dot, t, s);
  double a[2] = {
      gains_.kp_x * s[PantographPlant::kEx] + gains_.kd_x * s[PantographPlant::kExDot],
      gains_.kp_y * s[PantographPlant::kEy] + gains_.kd_y * s[PantographPlant::kEyDot]};
  // The same draws, in the same order, as TaskSpacePdPolicy::SampleAction.
  a[0] += gains_.noise_sd * StandardNormal(rng_);
  a[1] += gains_.noise_sd * StandardNormal(rng_);
  *action = Eigen::Vector2d(a[0], a[1]);
  return plant_.JointTorque(s, a);
}

Eigen::Vector2d HoldTorque(double kp, double kd, const Eigen::Vector2d& target,
                           const EncoderReading& reading) {
  return {kp * (target.x() - reading.q1) - kd * reading.q1_dot,
          kp * (target.y() - reading.q2) - kd * reading.q2_dot};
}

bool RampTarget(const Eigen::Vector2d& goal, double max_step, Eigen::Vector2d* target) {
  bool there = true;
  for (int i = 0; i < 2; ++i) {
    const double remaining = goal[i] - (*target)[i];
    if (std::abs(remaining) <= max_step) {
      (*target)[i] = goal[i];
    } else {
      (*target)[i] += remaining > 0.0 ? max_step : -max_step;
      there = false;
    }
  }
  return there;
}

}  // namespace bps::link
