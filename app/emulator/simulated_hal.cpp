#include "simulated_hal.h"

#include <time.h>

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "link/device/device_limits.h"
#include "plants/pantograph/five_bar_kinematics.h"

namespace bps::emulator {

std::uint64_t MonotonicMicroseconds() {
  timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::uint64_t>(now.tv_sec) * 1000000u +
         static_cast<std::uint64_t>(now.tv_nsec) / 1000u;
}

namespace {

// The plant steps with a task-space action under the plain-PD law, tau = J^T a: the action
// that gives the written torques is a = J^-T tau (exactly 0 for zero torque).
PantographParameters AsTorqueDriven(PantographParameters p) {
  p.control_law = PantographControlLaw::kPlainPd;
  return p;
}

}  // namespace

SimulatedHal::SimulatedHal(const PantographParameters& plant, const SensorOptions& sensor,
                           std::uint64_t seed, FaultyLine& line, std::uint64_t start_us)
    : plant_(AsTorqueDriven(plant)), sensor_(sensor), rng_(seed), line_(line),
      start_us_(start_us) {
  const Eigen::Vector2d home = plant_.HomeAngles();
  plant_.MakeState(home.x() + 0.05, home.y() - 0.03, 0.0, 0.0, 0.0, state_);
}

void SimulatedHal::PutBackAtHome() {
  const Eigen::Vector2d home = plant_.HomeAngles();
  plant_.MakeState(home.x(), home.y(), 0.0, 0.0, 0.0, state_);
}

bool SimulatedHal::ArmWhereTheDeviceWorks(const link::DeviceConfig& device) const {
  link::EncoderReading truth;
  truth.q1 = state_[PantographPlant::kQ1];
  truth.q2 = state_[PantographPlant::kQ2];
  truth.q1_dot = state_[PantographPlant::kQ1Dot];
  truth.q2_dot = state_[PantographPlant::kQ2Dot];
  Eigen::Vector2d position;
  return link::CheckReading(device.plant.geometry, device.plant.singularity_margin, device.limits,
                            truth, &position) == link::FaultCause::kNone;
}

double SimulatedHal::Measure(double angle) {
  if (sensor_.noise_sd > 0.0) angle += sensor_.noise_sd * StandardNormal(rng_);
  if (sensor_.encoder_counts > 0) {
    const double count = 2.0 * std::numbers::pi / sensor_.encoder_counts;
    angle = std::round(angle / count) * count;
  }
  return angle;
}

link::EncoderReading SimulatedHal::ReadEncoders() {
  link::EncoderReading reading;
  reading.q1 = Measure(state_[PantographPlant::kQ1]);
  reading.q2 = Measure(state_[PantographPlant::kQ2]);
  reading.q1_dot = state_[PantographPlant::kQ1Dot];
  reading.q2_dot = state_[PantographPlant::kQ2Dot];
  return reading;
}

void SimulatedHal::WriteTorques(double tau1, double tau2) {
  tau1_ = tau1;
  tau2_ = tau2;
}

bool SimulatedHal::SendBytes(link::PeerId peer, const std::uint8_t* data, std::size_t size) {
  return line_.Send(MonotonicMicroseconds() - start_us_, peer, data, size);
}

void SimulatedHal::StepPlant() {
  double action[2] = {0.0, 0.0};
  if (tau1_ != 0.0 || tau2_ != 0.0) {
    const Eigen::Matrix2d jacobian =
        FiveBarJacobian(plant_.parameters().geometry, state_[PantographPlant::kQ1],
                        state_[PantographPlant::kQ2]);
    const Eigen::Vector2d a = jacobian.transpose().partialPivLu().solve(
        Eigen::Vector2d(tau1_, tau2_));
    action[0] = a.x();
    action[1] = a.y();
  }
  double next[PantographPlant::kStateDim];
  if (!plant_.Step(state_, action, next, rng_)) ++plant_failures_;
  for (int i = 0; i < PantographPlant::kStateDim; ++i) state_[i] = next[i];
}

}  // namespace bps::emulator
