#pragma once
/// The device core's hardware, simulated: encoders read from a PantographPlant that is stepped
/// (RK4, the plant's own Step, 1 ms) with the torques the core wrote, optionally with sensor
/// noise and encoder quantisation; bytes go out through the faulty line; the clock is
/// CLOCK_MONOTONIC in microseconds (absolute, so that a test on the same machine can compare
/// the device's telemetry times with its own clock).
///
/// The simulated robot starts at rest a little away from home (q = home + (0.05, -0.03) rad),
/// as a robot left where it stopped: Home has something to do.

#include <cstdint>

#include "faulty_line.h"
#include "link/device/device_core.h"
#include "link/device/device_hal.h"
#include "plants/pantograph/pantograph.h"
#include "rollout/random.h"

namespace bps::emulator {

/// CLOCK_MONOTONIC, microseconds.
std::uint64_t MonotonicMicroseconds();

struct SensorOptions {
  double noise_sd = 0.0;   ///< Gaussian noise on each measured angle, rad (rates are exact)
  int encoder_counts = 0;  ///< counts per revolution; 0 = no quantisation
};

class SimulatedHal final : public link::DeviceHal {
 public:
  /// `plant`'s torque_limit should be at least the device's (the motors can do what the
  /// device allows; the device enforces its own limit).
  SimulatedHal(const PantographParameters& plant, const SensorOptions& sensor,
               std::uint64_t seed, FaultyLine& line, std::uint64_t start_us);

  link::EncoderReading ReadEncoders() override;
  void WriteTorques(double tau1, double tau2) override;
  std::uint64_t NowMicroseconds() override { return MonotonicMicroseconds(); }
  bool SendBytes(link::PeerId peer, const std::uint8_t* data, std::size_t size) override;

  /// One control period with the torques last written (zero-order hold).
  void StepPlant();
  /// The operator's hands: the arm put back at rest at home (as a lab does before clearing a
  /// workspace or singularity fault, when the arm has coasted where the motors cannot bring it
  /// back under the device's own limits).
  void PutBackAtHome();
  /// Whether the true arm (not the noisy measurement) is inside the device's workspace box and
  /// away from its singularities (device_limits.h's test).
  bool ArmWhereTheDeviceWorks(const link::DeviceConfig& device) const;
  double q1() const { return state_[PantographPlant::kQ1]; }
  double q2() const { return state_[PantographPlant::kQ2]; }
  double tau1() const { return tau1_; }
  double tau2() const { return tau2_; }
  /// Steps on which the plant reported a failure state (left its own box, non-finite):
  /// the device core decides what to do; this only counts.
  std::uint64_t plant_failures() const { return plant_failures_; }

 private:
  double Measure(double angle);

  PantographPlant plant_;
  SensorOptions sensor_;
  Rng rng_;
  FaultyLine& line_;
  std::uint64_t start_us_;
  double state_[PantographPlant::kStateDim];
  double tau1_ = 0.0, tau2_ = 0.0;
  std::uint64_t plant_failures_ = 0;
};

}  // namespace bps::emulator
