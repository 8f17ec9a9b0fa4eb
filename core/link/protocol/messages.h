#pragma once
/// The messages of the pantograph link (core/link/PROTOCOL.md is the firmware engineer's
/// reference; this header is its C++ form). Plain structs, no allocation, no exceptions: the
/// device core (core/link/device/) compiles with -fno-exceptions -fno-rtti.
///
/// Units are SI throughout (m, rad, s, N m). Gains and reference parameters travel as IEEE-754
/// binary64, telemetry as binary32 (its 1 kHz stream must fit a 921600 baud line), all
/// little-endian. "Host" is the workbench or `bps hw`, "device" the robot's controller or the
/// emulator.

#include <cstddef>
#include <cstdint>

namespace bps::link {

inline constexpr std::uint8_t kProtocolVersion = 1;

enum class MessageType : std::uint8_t {
  // Session.
  kHello = 0x01,          ///< host -> device: asks for a session
  kHelloReply = 0x02,     ///< device -> host: the session id, the device's limits
  kHeartbeat = 0x03,      ///< both ways
  // Commands (host -> device; each is answered by an Ack).
  kSetGains = 0x10,
  kStartEpisode = 0x11,
  kStopEpisode = 0x12,    ///< plain stop: end the episode, hold position
  kEmergencyStop = 0x13,  ///< latched: torques zero, nothing moves until ClearFault then Enable
  kClearFault = 0x14,
  kEnable = 0x15,
  kHome = 0x16,           ///< move to cw and hold
  kStatusRequest = 0x17,
  kResendTelemetry = 0x18,  ///< ask again for telemetry samples lost on the way
  kDisable = 0x19,        ///< motors off (torques zero), back to idle; not a fault
  // Device -> host.
  kTelemetry = 0x20,
  kEpisodeEnd = 0x21,
  kStatus = 0x22,
  kAck = 0x23,
  kError = 0x24,
};

/// True for the types listed above.
bool IsKnownMessageType(std::uint8_t type);
/// "hello", "set_gains", ...; "unknown" otherwise.
const char* MessageTypeName(MessageType type);

/// The device's state machine (PROTOCOL.md, "States").
enum class DeviceState : std::uint8_t {
  kIdle = 0,      ///< motors off, torques zero
  kHoming = 1,    ///< moving to cw
  kReady = 2,     ///< motors on, holding position
  kRunning = 3,   ///< an episode runs the learned controller
  kFaulted = 4,   ///< torques zero after a fault; ClearFault -> idle
  kEStopped = 5,  ///< torques zero, latched; ClearFault -> idle
};
const char* DeviceStateName(DeviceState state);

/// Why the device faulted or an episode did not complete.
enum class FaultCause : std::uint8_t {
  kNone = 0,
  kWatchdog = 1,       ///< no valid frame from the session's host within the watchdog time
  kEmergencyStop = 2,  ///< an EmergencyStop frame
  kWorkspace = 3,      ///< the end effector left the device's workspace box
  kSingularity = 4,    ///< too close to a singular configuration
  kSensor = 5,         ///< a non-finite or implausible encoder reading
  kHostStop = 6,       ///< a StopEpisode from the host (an episode end, not a fault)
  kDisabled = 7,       ///< a Disable from the host during an episode (an episode end)
};
const char* FaultCauseName(FaultCause cause);

/// The device's control law for episodes (pantograph.h, PantographControlLaw).
enum class ControlLaw : std::uint8_t {
  kPlainPd = 0,         ///< tau = J^T a, a a task force (N)
  kComputedTorque = 1,  ///< a the commanded task acceleration (m/s^2)
};

/// Capability bits in HelloReply::capabilities.
enum Capability : std::uint32_t {
  kCapPlainPd = 1u << 0,
  kCapComputedTorque = 1u << 1,
  kCapHoming = 1u << 2,
  kCapTelemetryResend = 1u << 3,
};

/// Status bits, in Heartbeat, Status and every telemetry sample.
enum StatusFlag : std::uint16_t {
  kFlagMotorsEnabled = 1u << 0,
  kFlagHomed = 1u << 1,          ///< at cw within the home tolerance, at rest
  kFlagGainsSet = 1u << 2,
  kFlagTorqueSaturated = 1u << 3,  ///< a commanded torque exceeded the device's limit
  kFlagTorqueZero = 1u << 4,     ///< the torques written this tick are exactly zero
  kFlagSessionActive = 1u << 5,
};

/// The device's limits, sent in HelloReply. The device enforces them whatever it is sent.
struct DeviceLimits {
  double torque_limit = 1.0;        ///< |tau_i| <= this, N m
  double workspace_x_min = -0.11;   ///< workspace box, absolute end-effector coordinates, m
  double workspace_x_max = 0.11;
  double workspace_y_min = 0.10;
  double workspace_y_max = 0.33;
  double max_episode_duration = 10.0;  ///< s
  std::uint16_t watchdog_ms = 100;     ///< host silence that faults the device
  std::uint16_t control_rate_hz = 1000;
  std::uint16_t samples_per_telemetry_frame = 10;
};

struct Hello {
  std::uint32_t client_nonce = 0;  ///< echoed in HelloReply, to match the reply to the request
};

struct HelloReply {
  std::uint32_t session_id = 0;  ///< nonzero; every later frame of the session carries it
  std::uint32_t client_nonce = 0;
  std::uint32_t capabilities = 0;  ///< Capability bits
  DeviceLimits limits;
  char device_name[24] = {};       ///< NUL-padded ASCII, e.g. "bps-pantograph-emulator"
};

/// Sent by the host at least every watchdog_ms / 4 and by the device every 50 ms.
struct Heartbeat {
  std::uint64_t sender_time_us = 0;  ///< the sender's monotonic clock
  std::uint64_t echo_time_us = 0;    ///< the last sender_time_us received from the peer (RTT)
  DeviceState state = DeviceState::kIdle;  ///< the device's (the host sends kIdle)
  FaultCause fault = FaultCause::kNone;
  std::uint16_t flags = 0;                 ///< StatusFlag bits (device -> host)
};

/// theta of the task-space PD policy (task_space_pd_policy.h): a = (kp_x e_x + kd_x e_x_dot,
/// kp_y e_y + kd_y e_y_dot) + noise_sd N(0, I_2), in the law's unit.
struct SetGains {
  ControlLaw law = ControlLaw::kPlainPd;
  double kp_x = 0.0, kp_y = 0.0, kd_x = 0.0, kd_y = 0.0;
  double noise_sd = 0.0;  ///< exploration noise, in the action's unit (N or m/s^2), >= 0
};

/// The circle to track (circle_reference.h).
struct ReferenceParameters {
  double center_x = 0.0, center_y = 0.22514;  ///< m
  double radius = 0.02;                       ///< m
  double period = 2.5;                        ///< s per revolution
  double ramp_time = 0.5;                     ///< s
  double phase = 0.0;                         ///< rad
};

struct StartEpisode {
  std::uint32_t episode_id = 0;  ///< chosen by the host, nonzero, new for every episode
  std::uint32_t ticks = 5000;    ///< episode length in control ticks (1 ms each at 1 kHz)
  std::uint64_t noise_seed = 0;  ///< seeds the device's exploration noise
  ReferenceParameters reference;
};

struct StopEpisode {
  std::uint32_t episode_id = 0;
};

struct ResendTelemetry {
  std::uint32_t episode_id = 0;
  std::uint32_t first_tick = 1;  ///< 1-based
  std::uint16_t count = 0;       ///< samples, <= kMaxSamplesPerTelemetry per reply frame
};

/// One 1 kHz control tick as the device measured and commanded it.
struct TelemetrySample {
  float q1 = 0, q2 = 0;            ///< measured motor joint angles, rad
  float q1_dot = 0, q2_dot = 0;    ///< rad/s
  float x = 0, y = 0;              ///< end effector (forward kinematics of q), m
  float a_x = 0, a_y = 0;          ///< the task-space action of the policy, noise included
  float tau_cmd1 = 0, tau_cmd2 = 0;  ///< commanded torques before saturation, N m
  float tau1 = 0, tau2 = 0;          ///< applied torques (after the device's limits), N m
  std::uint16_t flags = 0;           ///< StatusFlag bits
};

inline constexpr int kMaxSamplesPerTelemetry = 16;

struct Telemetry {
  std::uint64_t device_time_us = 0;  ///< of the first sample
  std::uint32_t episode_id = 0;      ///< 0 outside an episode
  std::uint32_t first_tick = 0;      ///< 1-based tick of samples[0] in the episode (0 outside)
  DeviceState state = DeviceState::kIdle;
  std::uint8_t count = 0;            ///< 1..kMaxSamplesPerTelemetry
  TelemetrySample samples[kMaxSamplesPerTelemetry];
};

enum class EpisodeResult : std::uint8_t {
  kCompleted = 0,  ///< ran all ticks
  kFailed = 1,     ///< the device stopped it (cause: workspace, singularity, sensor)
  kStopped = 2,    ///< the host's StopEpisode or Disable
  kAborted = 3,    ///< e-stop or watchdog
};
const char* EpisodeResultName(EpisodeResult result);

struct EpisodeEnd {
  std::uint32_t episode_id = 0;
  EpisodeResult result = EpisodeResult::kCompleted;
  FaultCause cause = FaultCause::kNone;
  std::uint32_t ticks_run = 0;  ///< samples recorded (1..ticks)
};

struct Status {
  DeviceState state = DeviceState::kIdle;
  FaultCause fault = FaultCause::kNone;
  std::uint16_t flags = 0;
  std::uint32_t episode_id = 0;      ///< the running or last episode
  std::uint32_t frames_received = 0;  ///< valid frames from the session's host
  std::uint32_t crc_errors = 0;
  std::uint32_t dropped_frames = 0;  ///< refused: wrong session, replayed, bad version, ...
  std::uint32_t watchdog_trips = 0;
  float q1 = 0, q2 = 0;              ///< rad
};

enum class AckResult : std::uint8_t {
  kOk = 0,
  kWrongState = 1,   ///< the command is not allowed in the device's state
  kBadArgument = 2,  ///< a field out of range (non-finite gains, too many ticks, ...)
  kUnsupported = 3,  ///< a capability the device lacks
};
const char* AckResultName(AckResult result);

struct Ack {
  std::uint32_t acked_sequence = 0;
  MessageType acked_type = MessageType::kHello;
  AckResult result = AckResult::kOk;
  DeviceState state = DeviceState::kIdle;  ///< after the command
  std::uint16_t flags = 0;                 ///< after the command (kFlagTorqueZero for an e-stop)
};

enum class ErrorCode : std::uint8_t {
  kBusy = 1,            ///< another host holds the session
  kNoSession = 2,       ///< a command without a completed handshake
  kBadVersion = 3,
  kMalformed = 4,       ///< a payload of the wrong length for its type
};

const char* ErrorCodeName(ErrorCode code);

struct Error {
  ErrorCode code = ErrorCode::kMalformed;
  std::uint32_t related_sequence = 0;
};

}  // namespace bps::link
