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
/// limits and writes the torques (every tick, zeros included), and sends telemetry, heartbeats
/// and episode ends.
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
///
/// States, commands, sessions and timing are PROTOCOL.md's sections 6-10; this core is the
/// reference device, with these choices where the protocol leaves room or the device is
/// stricter:
///   - Commands are processed in the OnBytes call that decoded them (at once, not at the next
///     tick): an EmergencyStop writes zero torques through the HAL before its Ack is sent.
///   - In kEStopped every command is refused with kWrongState except EmergencyStop (ok, no
///     change), ClearFault (-> kIdle) and the queries StatusRequest and ResendTelemetry (the
///     latch: nothing but ClearFault leaves it, and nothing is configured while it holds).
///   - StartEpisode is also refused (kBadArgument) when the reference circle (centre +-
///     radius) leaves the workspace box.
///   - ResendTelemetry: up to 64 requests wait at once (kBadArgument beyond);
///     their samples go out one frame per tick besides the live stream.
///   - Error{kNoSession} and Error{kBusy} for non-Hello frames share one rate limit (one per
///     100 ms); a Hello from another peer always gets its Error{kBusy}.
///   - The sample of a faulting tick (a = 0, tau_cmd = 0, tau = 0) is the episode's last.
/// The session id is drawn from the HAL's clock at construction and at each Hello (no OS
/// randomness): unpredictable enough to tell sessions apart, not a secret.

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "link/device/device_controller.h"
#include "link/device/device_hal.h"
#include "link/device/episode_record.h"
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

/// nullptr when `config` is usable, otherwise what is wrong with it (a static string naming the
/// field): non-positive gains or rates, limits that are not finite or form an empty box, a
/// control rate that is not 1 / plant.dt, samples_per_telemetry_frame outside
/// 1..kMaxSamplesPerTelemetry, an unreachable home. The core runs with any config, but a
/// harness should refuse a bad one.
const char* CheckDeviceConfig(const DeviceConfig& config);

/// Counters the harness can print (the host sees some of them in Status).
struct DeviceCounters {
  std::uint64_t frames_accepted = 0;
  std::uint64_t frames_wrong_session = 0;  ///< wrong session id or wrong peer
  std::uint64_t frames_replayed = 0;
  std::uint64_t frames_malformed = 0;      ///< valid frame, bad payload
  std::uint64_t commands_refused = 0;      ///< acknowledged with a non-kOk result
  std::uint64_t errors_suppressed = 0;     ///< Error replies left out by the rate limit
  std::uint64_t watchdog_trips = 0;        ///< faults for host silence (motors were on)
  std::uint64_t sessions_opened = 0;
  std::uint64_t sessions_expired = 0;      ///< ended by silence or by the host's new Hello
  std::uint64_t ticks = 0;
  std::uint64_t frames_sent = 0;
  std::uint64_t send_failures = 0;
};

class DeviceCore {
 public:
  /// `hal` must outlive the core. Allocates nothing after this.
  DeviceCore(const DeviceConfig& config, DeviceHal& hal);

  /// Bytes from `peer` (nonzero; bytes from peer 0 are ignored).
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
  static constexpr int kMaxPendingResends = 64;
  struct ResendRange {
    std::uint32_t first = 0, count = 0;
  };

  void OnFrame(PeerId peer, const Frame& frame);
  void OnHello(PeerId peer, const Frame& frame);
  void OnCommand(const Frame& frame);
  // The commands; each returns its Ack's result and acts only when that is kOk.
  AckResult OnSetGains(const SetGains& gains);
  AckResult OnStartEpisode(const StartEpisode& start);
  AckResult OnStopEpisode(const StopEpisode& stop);
  AckResult OnResend(const ResendTelemetry& resend);
  AckResult OnEmpty(MessageType type);
  // Sends the running episode's EpisodeEnd after flushing the telemetry pack, clears homed;
  // the caller sets the next state.
  void EndEpisode(EpisodeResult result, FaultCause cause);
  // Outside a tick: torques zero now, state kFaulted with `cause`, the episode ended.
  void Fault(FaultCause cause);
  // The host is gone (silence, or a new session from it): faulted if the motors were on,
  // then the session ends.
  void ExpireSession();
  void OpenSession(PeerId peer, std::uint32_t nonce, std::uint32_t hello_sequence);
  void ZeroTorquesNow();
  void HoldHere();  // hold target = the last measured joints

  std::uint16_t Flags() const;
  bool MotorsOn() const;
  void AddTelemetry(const TelemetrySample& sample, std::uint64_t time_us, std::uint32_t tick);
  void FlushTelemetry();
  // One frame of the oldest pending resend, if any.
  void ServeResend();
  void SendHeartbeat(std::uint64_t now);
  void SendStatus();
  void SendAck(const Frame& frame, AckResult result);
  // Error outside the session (session id 0, sequence 0); `limited` applies the rate limit.
  void SendError(PeerId peer, ErrorCode code, std::uint32_t related_sequence, bool limited);
  // Encodes `message` in the session, or with session id 0 and sequence 0 when `in_session`
  // is false, and hands it to the HAL.
  template <typename T>
  void Send(PeerId peer, const T& message, bool in_session = true);
  void SendEncoded(PeerId peer, std::size_t size);

  DeviceConfig config_;
  DeviceHal& hal_;
  PantographPlant device_plant_;  // the device's model with its own reference (home, FK)
  EpisodeController controller_;
  EpisodeRecord record_;
  StreamDecoder decoder_;
  DeviceCounters counters_;
  std::uint8_t tx_[kMaxFrameSize];

  // Session.
  bool session_live_ = false;
  std::uint32_t session_id_ = 0;
  PeerId session_peer_ = 0;
  std::uint32_t session_nonce_ = 0;
  std::uint64_t session_salt_ = 0;
  SequenceTracker host_sequence_;
  std::uint32_t tx_sequence_ = 0;
  std::uint64_t last_valid_us_ = 0;
  std::uint64_t last_heartbeat_us_ = 0;
  std::uint64_t host_time_us_ = 0;  // the host's last Heartbeat time, echoed
  bool error_sent_ = false;
  std::uint64_t last_error_us_ = 0;  // of the last rate-limited Error
  PeerId last_rx_peer_ = 0;
  HelloReply hello_reply_;

  // State machine.
  DeviceState state_ = DeviceState::kIdle;
  FaultCause fault_ = FaultCause::kNone;
  bool homed_ = false;
  bool gains_set_ = false;
  SetGains gains_;
  Eigen::Vector2d hold_target_ = Eigen::Vector2d::Zero();
  EncoderReading reading_;
  Eigen::Vector2d tau_ = Eigen::Vector2d::Zero();
  bool saturated_ = false;

  // Episode: the running or last one.
  std::uint32_t episode_id_ = 0;
  std::uint32_t episode_ticks_ = 0;
  std::uint32_t tick_ = 0;  // ticks run
  ResendRange resends_[kMaxPendingResends];
  int resend_head_ = 0, resend_count_ = 0;

  // Telemetry being packed.
  Telemetry pack_;
  std::uint32_t idle_countdown_ = 0;
};

}  // namespace bps::link
