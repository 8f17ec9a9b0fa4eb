#pragma once
/// The device's control laws, one tick each: measured joints in, commanded joint torques out
/// (N m, before the device's torque limit, device_limits.h).
///
///  - Episodes (EpisodeController): the task-space PD of SetGains (task_space_pd_policy.h),
///        a = (kp_x e_x + kd_x e_x_dot, kp_y e_y + kd_y e_y_dot) + noise_sd (n_x, n_y),
///    n ~ N(0, I_2) drawn x then y from an Rng seeded with StartEpisode::noise_seed, on the state
///    PantographPlant::MakeState builds from the measured joints at t = (tick - 1) dt, and
///    tau = PantographPlant::JointTorque(s, a) of a plant with the device's model, the
///    episode's reference and law, and no saturation: the simulator's law, line for line.
///  - Holding and homing: joint-space PD to a target, tau = kp (q_target - q) - kd q_dot;
///    homing moves the target to the home angles along a ramp of bounded speed (RampTarget).

#include <cstdint>

#include <Eigen/Core>

#include "link/device/device_hal.h"
#include "link/protocol/messages.h"
#include "plants/pantograph/pantograph.h"
#include "rollout/random.h"

namespace bps::link {

/// The plant the episode law runs on: `device` (geometry, mass model, dt) with the law of
/// `law`, the reference of `reference` and a torque limit of +infinity (JointTorque then
/// returns the commanded torque; the device limits it afterwards).
PantographParameters EpisodePlantParameters(const PantographParameters& device, ControlLaw law,
                                            const ReferenceParameters& reference);

class EpisodeController {
 public:
  /// Prepares an episode (no allocation: the plant is a value).
  void Start(const PantographParameters& device, const SetGains& gains,
             const ReferenceParameters& reference, std::uint64_t noise_seed);
  /// The commanded torque at 1-based episode tick `tick` for the measured `reading`; *action
  /// gets a (N or m/s^2, noise included).
  Eigen::Vector2d Command(const EncoderReading& reading, std::uint32_t tick,
                          Eigen::Vector2d* action);
  const PantographPlant& plant() const { return plant_; }

 private:
  PantographPlant plant_;
  SetGains gains_;
  Rng rng_;
};

/// tau = kp (target - q) - kd q_dot, N m.
Eigen::Vector2d HoldTorque(double kp, double kd, const Eigen::Vector2d& target,
                           const EncoderReading& reading);

/// Moves *target towards `goal` by at most `max_step` per joint (rad); true once it is there.
bool RampTarget(const Eigen::Vector2d& goal, double max_step, Eigen::Vector2d* target);

}  // namespace bps::link
