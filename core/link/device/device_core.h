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
/// States and commands (design of the link; a command not allowed in a state is answered with
/// Ack{kWrongState} and changes nothing; a field out of range with Ack{kBadArgument}):
///   kIdle    --Enable--> kReady (motors on, holding the position measured at the Enable)
///   kReady   --Home--> kHoming --(at the home angles within home_tolerance, |q_dot| <=
///            home_rate_tolerance)--> kReady + homed
///   kReady + homed + gains set --StartEpisode--> kRunning --(ticks done)--> kReady
///            (EpisodeEnd completed; homed cleared: every episode needs a Home first)
///   kRunning --StopEpisode (same episode id)--> kReady (EpisodeEnd stopped, kHostStop)
///   kReady, kHoming, kRunning --Disable--> kIdle (EpisodeEnd stopped, kDisabled if running)
///   kHoming, kReady, kRunning --watchdog / workspace / singularity / sensor--> kFaulted
///            (torques zero at once; EpisodeEnd aborted (watchdog) or failed (the others))
///   any state --EmergencyStop--> kEStopped (latched; EpisodeEnd aborted if running)
///   kFaulted, kEStopped --ClearFault--> kIdle
/// SetGains is accepted in kIdle, kReady and kHoming. Queries change nothing and are answered
/// in every state: Heartbeat (feeds the watchdog), StatusRequest (answered with Status, no
/// Ack), ResendTelemetry (Ack, then the samples in frames of up to kMaxSamplesPerTelemetry;
/// kBadArgument unless the range is recorded for that episode id). EmergencyStop in kEStopped
/// is acknowledged kOk again (the host re-sends it until it sees an Ack).
///
/// Session: a Hello with no live session, or from the session's peer with a new client_nonce,
/// opens a session (a new nonzero id; a running episode of the old session ends aborted); a
/// repeated Hello (same peer, same nonce) gets the same HelloReply again; a Hello from another
/// peer while the session is live gets Error{kBusy}. Other frames from another peer get
/// Error{kBusy}, frames from the session's peer with another session id (or with no session)
/// Error{kNoSession}; both are counted in frames_wrong_session and change nothing. The session
/// expires after watchdog_ms of silence (faulting the device first if its motors were on).
/// HelloReply and the Errors above carry session id 0 in the header (frame.h); every other
/// device frame carries the session id, with sequence numbers from 1 per session.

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
  std::uint64_t watchdog_trips = 0;        ///< faults for host silence (motors were on)
  std::uint64_t sessions_opened = 0;
  std::uint64_t sessions_expired = 0;      ///< the host silent for watchdog_ms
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
  void OnFrame(PeerId peer, const Frame& frame);
  void OnHello(PeerId peer, const Frame& frame);
  void OnCommand(const Frame& frame);
  // The commands with a payload; each returns the Ack's result.
  AckResult OnSetGains(const SetGains& gains);
  AckResult OnStartEpisode(const StartEpisode& start);
  AckResult OnStopEpisode(const StopEpisode& stop);
  // Sends the running episode's EpisodeEnd after flushing the telemetry pack, clears homed;
  // the caller sets the next state.
  void EndEpisode(EpisodeResult result, FaultCause cause);
  // Torques zero now, state kFaulted with `cause`.
  void Fault(FaultCause cause);
  void ExpireSession();
  void HoldHere();  // hold target = the last measured joints

  std::uint16_t Flags() const;
  bool MotorsOn() const;
  void AddTelemetry(const TelemetrySample& sample, std::uint64_t time_us, std::uint32_t tick);
  void FlushTelemetry();
  // Recorded ticks first .. first + count - 1 again, in frames of kMaxSamplesPerTelemetry.
  void SendRecorded(std::uint32_t first_tick, std::uint32_t count);
  void SendHeartbeat(std::uint64_t now);
  void SendStatus();
  void SendAck(const Frame& frame, AckResult result);
  void SendError(PeerId peer, ErrorCode code, std::uint32_t related_sequence);
  // Encodes `message` in the session (or, with `in_session` false, with session id 0) and
  // hands it to the HAL.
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
  std::uint32_t unsessioned_sequence_ = 0;
  std::uint64_t last_valid_us_ = 0;
  std::uint64_t last_heartbeat_us_ = 0;
  std::uint64_t host_time_us_ = 0;  // the host's last Heartbeat time, echoed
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

  // Episode.
  std::uint32_t episode_id_ = 0;
  std::uint32_t episode_ticks_ = 0;
  std::uint32_t tick_ = 0;  // ticks run in the current episode

  // Telemetry being packed.
  Telemetry pack_;
  std::uint32_t idle_countdown_ = 0;
};

}  // namespace bps::link
