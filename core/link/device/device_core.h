#pragma once
/// The device side of the pantograph link: protocol handling, the state machine, the watchdog,
/// the latched emergency stop, torque and workspace limits and the 1 kHz controller, behind
/// DeviceHal. The emulator (app/emulator) runs it with a simulated plant; a lab can run it on
/// its real-time target. Compiled with -fno-exceptions -fno-rtti (the portable-core check in
/// core/CMakeLists.txt); no allocation after construction.
///
/// The harness calls, from one thread:
///   - OnBytes(peer, data, size) whenever bytes arrive (any size, any split);
///   - OnDatagramEnd(peer) after each UDP datagram (not on a serial line);
///   - Tick() once per control period (1 ms at 1 kHz), on a steady clock.
/// Tick reads the encoders, checks the watchdog, runs the controller of the current state,
/// limits and writes the torques, and sends telemetry, heartbeats and episode ends.
///
/// Safety (PROTOCOL.md, "What the device guarantees"), whatever the host sends:
///   - a frame is acted on only if its CRC, version, type and payload are valid, it carries the
///     session id of the completed handshake, comes from the session's peer, and its sequence
///     number is newer than any seen (replays are dropped);
///   - no valid frame from the session's peer for watchdog_ms: torques zero, state kFaulted;
///   - EmergencyStop: torques zero in the same tick, state kEStopped, latched until ClearFault
///     (-> kIdle) and Enable (-> kReady); nothing else leaves kEStopped;
///   - |tau_i| <= torque_limit always; the end effector outside the workspace box: torques
///     zero, kFaulted (cause kWorkspace).

#include <cstddef>
#include <cstdint>

#include "link/device/device_hal.h"
#include "link/protocol/frame.h"
#include "link/protocol/messages.h"
#include "plants/pantograph/pantograph.h"
#include "rollout/random.h"

namespace bps::link {

struct DeviceConfig {
  /// The device's model of itself (geometry, and the mass model for computed torque); its
  /// reference fields are replaced by each StartEpisode's.
  PantographParameters plant;
  DeviceLimits limits;
  /// Joint-space PD that holds position (kReady) and drives homing, N m/rad and N m s/rad.
  double hold_kp = 2.0;
  double hold_kd = 0.05;
  /// Homing: joint speed of the ramp to the home angles (rad/s), and the tolerance that counts
  /// as home (rad, and rad/s at rest).
  double homing_speed = 0.5;
  double home_tolerance = 0.002;
  double home_rate_tolerance = 0.02;
  /// Telemetry frames per second outside episodes (one sample each).
  int idle_telemetry_hz = 25;
  /// Device heartbeat period, ms.
  int heartbeat_ms = 50;
  const char* device_name = "bps-pantograph";
};

/// Counters the harness can print (the host sees some of them in Status).
struct DeviceCounters {
  std::uint64_t frames_accepted = 0;
  std::uint64_t frames_wrong_session = 0;  ///< wrong session id or wrong peer
  std::uint64_t frames_replayed = 0;
  std::uint64_t frames_malformed = 0;      ///< valid frame, bad payload
  std::uint64_t commands_refused = 0;      ///< acknowledged with a non-kOk result
  std::uint64_t watchdog_trips = 0;
  std::uint64_t ticks = 0;
  std::uint64_t frames_sent = 0;
  std::uint64_t send_failures = 0;
};

class DeviceCore {
 public:
  /// `hal` must outlive the core. Allocates nothing after this.
  DeviceCore(const DeviceConfig& config, DeviceHal& hal);

  void OnBytes(PeerId peer, const std::uint8_t* data, std::size_t size);
  void OnDatagramEnd(PeerId peer);
  void Tick();

  DeviceState state() const;
  FaultCause fault() const;
  std::uint32_t session_id() const;
  PeerId session_peer() const;
  const DeviceCounters& counters() const;
  const DecoderCounters& decoder_counters() const;
  /// The torques written at the last tick, N m.
  double last_tau1() const;
  double last_tau2() const;

 private:
  // Members are device_core.cpp's to choose: fixed-size only (no heap after the
  // constructor), e.g. the decoder, the episode's telemetry ring for resends, the noise Rng.
};

}  // namespace bps::link
