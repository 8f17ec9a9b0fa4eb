// The device core: the session and frame rules, the command handlers and the 1 kHz tick
// (device_core.h gives the behaviour; this file follows it in the same order).

#include "link/device/device_core.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>

#include "link/device/device_limits.h"
#include "link/protocol/payload_codec.h"

namespace bps::link {

namespace {

// Longest episode the record holds: max_episode_duration at the control rate, at least one
// tick; an unusable duration gives the smallest record (CheckDeviceConfig reports it).
std::uint32_t RecordCapacity(const DeviceLimits& limits) {
  const double ticks = limits.max_episode_duration * limits.control_rate_hz;
  if (!(ticks >= 1.0)) return 1;
  // One hour at 1 kHz: a bound that keeps the record's allocation sane whatever the config.
  constexpr double kMaxTicks = 3600.0 * 1000.0;
  return static_cast<std::uint32_t>(ticks < kMaxTicks ? ticks : kMaxTicks);
}

int SamplesPerFrame(const DeviceLimits& limits) {
  const int n = limits.samples_per_telemetry_frame;
  return n < 1 ? 1 : (n > kMaxSamplesPerTelemetry ? kMaxSamplesPerTelemetry : n);
}

// splitmix64: spreads a counter and a time into a session id (no OS randomness on a device).
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

bool Finite(double x) { return std::isfinite(x); }

// A value as the wire carries it (PROTOCOL.md 1): every float finite. A non-finite reading
// (the sensor fault's own sample) travels as 0; a huge commanded torque from absurd gains is
// clamped to the largest float rather than overflowing to infinity.
float WireFloat(double value) {
  if (!std::isfinite(value)) return 0.0f;
  constexpr double kLargest = std::numeric_limits<float>::max();
  return static_cast<float>(std::clamp(value, -kLargest, kLargest));
}

TelemetrySample MakeSample(const EncoderReading& reading, const Eigen::Vector2d& x,
                           const Eigen::Vector2d& action, const Eigen::Vector2d& command,
                           const Eigen::Vector2d& tau, std::uint16_t flags) {
  TelemetrySample s;
  s.q1 = WireFloat(reading.q1);
  s.q2 = WireFloat(reading.q2);
  s.q1_dot = WireFloat(reading.q1_dot);
  s.q2_dot = WireFloat(reading.q2_dot);
  s.x = WireFloat(x.x());
  s.y = WireFloat(x.y());
  s.a_x = WireFloat(action.x());
  s.a_y = WireFloat(action.y());
  s.tau_cmd1 = WireFloat(command.x());
  s.tau_cmd2 = WireFloat(command.y());
  s.tau1 = WireFloat(tau.x());
  s.tau2 = WireFloat(tau.y());
  s.flags = flags;
  return s;
}

}  // namespace

const char* CheckDeviceConfig(const DeviceConfig& config) {
  const DeviceLimits& l = config.limits;
  if (!(Finite(l.torque_limit) && l.torque_limit > 0.0)) return "limits.torque_limit: must be > 0";
  if (!(Finite(l.workspace_x_min) && Finite(l.workspace_x_max) &&
        l.workspace_x_min < l.workspace_x_max)) {
    return "limits.workspace_x_min/max: must be finite with min < max";
  }
  if (!(Finite(l.workspace_y_min) && Finite(l.workspace_y_max) &&
        l.workspace_y_min < l.workspace_y_max)) {
    return "limits.workspace_y_min/max: must be finite with min < max";
  }
  if (!(Finite(l.max_episode_duration) && l.max_episode_duration > 0.0 &&
        l.max_episode_duration <= 3600.0)) {
    return "limits.max_episode_duration: must be in (0, 3600] s";
  }
  if (l.watchdog_ms < 1) return "limits.watchdog_ms: must be >= 1";
  if (l.control_rate_hz < 1) return "limits.control_rate_hz: must be >= 1";
  // The episode law's time base is plant.dt; the tick is 1 / control_rate_hz.
  if (!(Finite(config.plant.dt) &&
        std::abs(config.plant.dt * l.control_rate_hz - 1.0) < 1e-9)) {
    return "plant.dt: must be 1 / limits.control_rate_hz";
  }
  if (l.samples_per_telemetry_frame < 1 ||
      l.samples_per_telemetry_frame > kMaxSamplesPerTelemetry) {
    return "limits.samples_per_telemetry_frame: must be in 1..16";
  }
  if (!(Finite(config.hold_kp) && config.hold_kp > 0.0)) return "hold_kp: must be > 0";
  if (!(Finite(config.hold_kd) && config.hold_kd >= 0.0)) return "hold_kd: must be >= 0";
  if (!(Finite(config.homing_speed) && config.homing_speed > 0.0)) {
    return "homing_speed: must be > 0";
  }
  if (!(Finite(config.home_tolerance) && config.home_tolerance > 0.0)) {
    return "home_tolerance: must be > 0";
  }
  if (!(Finite(config.home_rate_tolerance) && config.home_rate_tolerance > 0.0)) {
    return "home_rate_tolerance: must be > 0";
  }
  if (config.idle_telemetry_hz < 1 || config.idle_telemetry_hz > l.control_rate_hz) {
    return "idle_telemetry_hz: must be in 1..limits.control_rate_hz";
  }
  if (config.heartbeat_ms < 1) return "heartbeat_ms: must be >= 1";
  const PantographPlant plant(config.plant);
  const Eigen::Vector2d home = plant.HomeAngles();
  if (!(Finite(home.x()) && Finite(home.y()))) return "plant: the home position is out of reach";
  return nullptr;
}

DeviceCore::DeviceCore(const DeviceConfig& config, DeviceHal& hal)
    : config_(config),
      hal_(hal),
      device_plant_(config.plant),
      record_(RecordCapacity(config.limits)) {
  hello_reply_.capabilities = kCapPlainPd | kCapComputedTorque | kCapHoming | kCapTelemetryResend;
  hello_reply_.limits = config_.limits;
  const char* name = config_.device_name ? config_.device_name : "";
  std::strncpy(hello_reply_.device_name, name, sizeof hello_reply_.device_name - 1);
  session_salt_ = hal_.NowMicroseconds();
}

// ---- Bytes and frames -----------------------------------------------------------------------

void DeviceCore::OnBytes(PeerId peer, const std::uint8_t* data, std::size_t size) {
  if (peer == 0) return;  // never a peer (device_hal.h): a harness bug must not open a session
  // A partial frame from one peer never joins bytes from another.
  if (peer != last_rx_peer_) {
    decoder_.EndOfDatagram();
    last_rx_peer_ = peer;
  }
  // In frame-sized pieces, so that the decoder's fixed buffer never has to drop bytes.
  while (size > 0) {
    const std::size_t chunk = size < kMaxFrameSize ? size : kMaxFrameSize;
    decoder_.Feed(data, chunk);
    data += chunk;
    size -= chunk;
    Frame frame;
    while (decoder_.Next(&frame)) OnFrame(peer, frame);
  }
}

void DeviceCore::OnDatagramEnd(PeerId) { decoder_.EndOfDatagram(); }

void DeviceCore::OnFrame(PeerId peer, const Frame& frame) {
  const std::uint32_t sequence = frame.header.sequence;
  if (frame.header.type == MessageType::kHello) {
    OnHello(peer, frame);
    return;
  }
  if (session_live_ && peer != session_peer_) {
    ++counters_.frames_wrong_session;
    SendError(peer, ErrorCode::kBusy, sequence, true);
    return;
  }
  if (!session_live_ || frame.header.session_id != session_id_) {
    ++counters_.frames_wrong_session;
    SendError(peer, ErrorCode::kNoSession, sequence, true);
    return;
  }
  if (host_sequence_.Classify(sequence) == SequenceTracker::Verdict::kReplay) {
    ++counters_.frames_replayed;
    return;
  }
  OnCommand(frame);
}

void DeviceCore::OnHello(PeerId peer, const Frame& frame) {
  Hello hello;
  if (!DecodeMessage(frame, &hello)) {
    ++counters_.frames_malformed;
    SendError(peer, ErrorCode::kMalformed, frame.header.sequence, true);
    return;
  }
  if (session_live_ && peer != session_peer_) {
    ++counters_.frames_wrong_session;
    SendError(peer, ErrorCode::kBusy, frame.header.sequence, false);
    return;
  }
  if (session_live_ && hello.client_nonce == session_nonce_) {
    // The same Hello again (our reply was lost, or the line duplicated it): the same answer,
    // and no new session (a replayed Hello must not reset the host's session).
    Send(peer, hello_reply_, false);
    return;
  }
  // The session's own host restarted: its old session ends as on silence.
  if (session_live_) ExpireSession();
  OpenSession(peer, hello.client_nonce, frame.header.sequence);
}

void DeviceCore::OpenSession(PeerId peer, std::uint32_t nonce, std::uint32_t hello_sequence) {
  const std::uint32_t previous = session_id_;
  std::uint64_t counter = counters_.sessions_opened;
  do {
    session_id_ = static_cast<std::uint32_t>(
        Mix(session_salt_ ^ Mix(hal_.NowMicroseconds() + (++counter << 20))));
  } while (session_id_ == 0 || session_id_ == previous);
  session_live_ = true;
  session_peer_ = peer;
  session_nonce_ = nonce;
  host_sequence_.Reset();
  host_sequence_.Classify(hello_sequence);  // 0 by PROTOCOL.md: then nothing is marked seen
  tx_sequence_ = 0;
  pack_.count = 0;
  last_valid_us_ = hal_.NowMicroseconds();
  // The first heartbeat goes out at the next tick.
  last_heartbeat_us_ = last_valid_us_ - static_cast<std::uint64_t>(config_.heartbeat_ms) * 1000;
  host_time_us_ = 0;
  ++counters_.sessions_opened;
  ++counters_.frames_accepted;
  hello_reply_.session_id = session_id_;
  hello_reply_.client_nonce = nonce;
  Send(peer, hello_reply_, false);
}

void DeviceCore::ExpireSession() {
  if (MotorsOn()) {
    ++counters_.watchdog_trips;
    Fault(FaultCause::kWatchdog);
  }
  pack_.count = 0;
  session_live_ = false;
  // Gains and recorded samples belong to the session (PROTOCOL.md 9 and 10).
  gains_set_ = false;
  record_.Start(0);
  resend_count_ = 0;
  ++counters_.sessions_expired;
}

// ---- Commands -------------------------------------------------------------------------------

void DeviceCore::OnCommand(const Frame& frame) {
  const MessageType type = frame.header.type;
  if (!IsWellFormed(frame) || type == MessageType::kHelloReply ||
      static_cast<std::uint8_t>(type) >= static_cast<std::uint8_t>(MessageType::kTelemetry)) {
    // A payload of the wrong size or with a bad field, or a device -> host type: not acted
    // on, no Ack, and it does not feed the watchdog (its sequence number counts as seen).
    ++counters_.frames_malformed;
    Error error;
    error.code = ErrorCode::kMalformed;
    error.related_sequence = frame.header.sequence;
    Send(session_peer_, error);
    return;
  }
  ++counters_.frames_accepted;
  last_valid_us_ = hal_.NowMicroseconds();
  switch (type) {
    case MessageType::kHeartbeat: {
      Heartbeat heartbeat;
      DecodeMessage(frame, &heartbeat);
      host_time_us_ = heartbeat.sender_time_us;
      return;  // not a command: no Ack
    }
    case MessageType::kEmergencyStop: {
      const bool was_running = state_ == DeviceState::kRunning;
      // Torques zero before anything else, then the Ack that says so, then the episode's end.
      ZeroTorquesNow();
      state_ = DeviceState::kEStopped;
      fault_ = FaultCause::kEmergencyStop;
      homed_ = false;
      idle_countdown_ = 0;
      SendAck(frame, AckResult::kOk);
      if (was_running) EndEpisode(EpisodeResult::kAborted, FaultCause::kEmergencyStop);
      return;
    }
    case MessageType::kSetGains: {
      SetGains gains;
      DecodeMessage(frame, &gains);
      SendAck(frame, OnSetGains(gains));
      return;
    }
    case MessageType::kStartEpisode: {
      StartEpisode start;
      DecodeMessage(frame, &start);
      SendAck(frame, OnStartEpisode(start));
      return;
    }
    case MessageType::kStopEpisode: {
      StopEpisode stop;
      DecodeMessage(frame, &stop);
      // OnStopEpisode sends the EpisodeEnd; its Ack follows.
      SendAck(frame, OnStopEpisode(stop));
      return;
    }
    case MessageType::kResendTelemetry: {
      ResendTelemetry resend;
      DecodeMessage(frame, &resend);
      SendAck(frame, OnResend(resend));
      return;
    }
    case MessageType::kStatusRequest:
      SendAck(frame, AckResult::kOk);
      SendStatus();
      return;
    default:
      SendAck(frame, OnEmpty(type));
      return;
  }
}

AckResult DeviceCore::OnEmpty(MessageType type) {
  const DeviceState s = state_;
  switch (type) {
    case MessageType::kClearFault:
      if (s == DeviceState::kIdle) return AckResult::kOk;  // no change: a resend
      if (s != DeviceState::kFaulted && s != DeviceState::kEStopped) return AckResult::kWrongState;
      state_ = DeviceState::kIdle;
      fault_ = FaultCause::kNone;
      return AckResult::kOk;
    case MessageType::kEnable:
      if (s == DeviceState::kReady) return AckResult::kOk;
      if (s != DeviceState::kIdle) return AckResult::kWrongState;
      reading_ = hal_.ReadEncoders();
      HoldHere();
      homed_ = false;
      state_ = DeviceState::kReady;
      return AckResult::kOk;
    case MessageType::kHome:
      if (s == DeviceState::kHoming) return AckResult::kOk;
      if (s != DeviceState::kReady) return AckResult::kWrongState;
      homed_ = false;
      state_ = DeviceState::kHoming;
      return AckResult::kOk;
    case MessageType::kDisable:
      if (s == DeviceState::kIdle) return AckResult::kOk;
      if (!MotorsOn()) return AckResult::kWrongState;
      if (s == DeviceState::kRunning) EndEpisode(EpisodeResult::kStopped, FaultCause::kDisabled);
      FlushTelemetry();
      ZeroTorquesNow();
      homed_ = false;
      state_ = DeviceState::kIdle;
      return AckResult::kOk;
    default:
      return AckResult::kUnsupported;  // not reached: every empty type is handled
  }
}

AckResult DeviceCore::OnSetGains(const SetGains& gains) {
  if (state_ == DeviceState::kRunning || state_ == DeviceState::kEStopped) {
    return AckResult::kWrongState;
  }
  if (!(Finite(gains.kp_x) && Finite(gains.kp_y) && Finite(gains.kd_x) && Finite(gains.kd_y) &&
        Finite(gains.noise_sd) && gains.noise_sd >= 0.0)) {
    return AckResult::kBadArgument;
  }
  if (gains.law != ControlLaw::kPlainPd && gains.law != ControlLaw::kComputedTorque) {
    return AckResult::kUnsupported;
  }
  gains_ = gains;
  gains_set_ = true;
  return AckResult::kOk;
}

AckResult DeviceCore::OnStartEpisode(const StartEpisode& start) {
  if (state_ == DeviceState::kRunning) {
    return start.episode_id == episode_id_ ? AckResult::kOk : AckResult::kWrongState;
  }
  if (state_ != DeviceState::kReady) return AckResult::kWrongState;
  // The episode that just ended: only a resend of its StartEpisode can carry its id.
  if (start.episode_id != 0 && start.episode_id == record_.episode_id()) return AckResult::kOk;
  if (!homed_ || !gains_set_) return AckResult::kWrongState;
  const ReferenceParameters& r = start.reference;
  const DeviceLimits& l = config_.limits;
  // The circle (centre +- radius) must lie in the workspace box: the device refuses to be
  // asked to leave it.
  const bool reference_ok =
      Finite(r.center_x) && Finite(r.center_y) && Finite(r.radius) && Finite(r.period) &&
      Finite(r.ramp_time) && Finite(r.phase) && r.radius >= 0.0 && r.period > 0.0 &&
      r.ramp_time >= 0.0 && r.center_x - r.radius >= l.workspace_x_min &&
      r.center_x + r.radius <= l.workspace_x_max && r.center_y - r.radius >= l.workspace_y_min &&
      r.center_y + r.radius <= l.workspace_y_max;
  if (start.episode_id == 0 || start.ticks < 1 || start.ticks > record_.capacity() ||
      !reference_ok) {
    return AckResult::kBadArgument;
  }
  FlushTelemetry();
  controller_.Start(config_.plant, gains_, r, start.noise_seed);
  record_.Start(start.episode_id);
  resend_count_ = 0;
  episode_id_ = start.episode_id;
  episode_ticks_ = start.ticks;
  tick_ = 0;
  state_ = DeviceState::kRunning;
  return AckResult::kOk;
}

AckResult DeviceCore::OnStopEpisode(const StopEpisode& stop) {
  if (state_ == DeviceState::kRunning) {
    if (stop.episode_id != episode_id_) return AckResult::kWrongState;
    EndEpisode(EpisodeResult::kStopped, FaultCause::kHostStop);
    HoldHere();
    state_ = DeviceState::kReady;
    return AckResult::kOk;
  }
  if (state_ == DeviceState::kEStopped) return AckResult::kWrongState;
  // The last episode's id: a resend of a stop that already happened (or came too late).
  return stop.episode_id != 0 && stop.episode_id == record_.episode_id() ? AckResult::kOk
                                                                          : AckResult::kWrongState;
}

AckResult DeviceCore::OnResend(const ResendTelemetry& resend) {
  // PROTOCOL.md 9: at most 1000 samples per request.
  constexpr std::uint32_t kMaxResendCount = 1000;
  if (record_.episode_id() == 0 || resend.episode_id != record_.episode_id() ||
      resend.count > kMaxResendCount || !record_.Holds(resend.first_tick, resend.count) ||
      resend_count_ >= kMaxPendingResends) {
    return AckResult::kBadArgument;
  }
  ResendRange& range = resends_[(resend_head_ + resend_count_) % kMaxPendingResends];
  range.first = resend.first_tick;
  range.count = resend.count;
  ++resend_count_;
  return AckResult::kOk;
}

void DeviceCore::EndEpisode(EpisodeResult result, FaultCause cause) {
  FlushTelemetry();
  EpisodeEnd end;
  end.episode_id = episode_id_;
  end.result = result;
  end.cause = cause;
  end.ticks_run = tick_;
  Send(session_peer_, end);
  homed_ = false;
}

void DeviceCore::Fault(FaultCause cause) {
  ZeroTorquesNow();
  if (state_ == DeviceState::kRunning) {
    EndEpisode(cause == FaultCause::kWatchdog ? EpisodeResult::kAborted : EpisodeResult::kFailed,
               cause);
  }
  FlushTelemetry();
  state_ = DeviceState::kFaulted;
  fault_ = cause;
  homed_ = false;
  idle_countdown_ = 0;
}

void DeviceCore::ZeroTorquesNow() {
  hal_.WriteTorques(0.0, 0.0);
  tau_ = Eigen::Vector2d::Zero();
  saturated_ = false;
}

void DeviceCore::HoldHere() { hold_target_ = Eigen::Vector2d(reading_.q1, reading_.q2); }

// ---- The tick -------------------------------------------------------------------------------

void DeviceCore::Tick() {
  const std::uint64_t now = hal_.NowMicroseconds();
  ++counters_.ticks;
  const std::uint64_t watchdog_us = static_cast<std::uint64_t>(config_.limits.watchdog_ms) * 1000;
  const bool silent =
      session_live_ && now >= last_valid_us_ && now - last_valid_us_ >= watchdog_us;
  FaultCause fault = silent && MotorsOn() ? FaultCause::kWatchdog : FaultCause::kNone;

  reading_ = hal_.ReadEncoders();
  Eigen::Vector2d x;
  const FaultCause check =
      CheckReading(config_.plant.geometry, config_.plant.singularity_margin, config_.limits,
                   reading_, &x);
  if (fault == FaultCause::kNone && MotorsOn()) fault = check;

  // The controller of the state, unless this tick faults.
  Eigen::Vector2d command = Eigen::Vector2d::Zero(), action = Eigen::Vector2d::Zero();
  bool arrived = false;
  if (fault == FaultCause::kNone) {
    switch (state_) {
      case DeviceState::kRunning:
        command = controller_.Command(reading_, tick_ + 1, &action);
        break;
      case DeviceState::kHoming:
        arrived = RampTarget(device_plant_.HomeAngles(),
                             config_.homing_speed / config_.limits.control_rate_hz,
                             &hold_target_);
        command = HoldTorque(config_.hold_kp, config_.hold_kd, hold_target_, reading_);
        break;
      case DeviceState::kReady:
        command = HoldTorque(config_.hold_kp, config_.hold_kd, hold_target_, reading_);
        break;
      default:
        break;
    }
    // Finite readings and gains can still overflow (huge gains): never guess a torque.
    if (MotorsOn() && !(Finite(command.x()) && Finite(command.y()))) fault = FaultCause::kSensor;
  }
  if (fault != FaultCause::kNone) command = action = Eigen::Vector2d::Zero();

  bool saturated = false;
  const Eigen::Vector2d tau = MotorsOn() && fault == FaultCause::kNone
                                  ? LimitTorque(command, config_.limits.torque_limit, &saturated)
                                  : Eigen::Vector2d::Zero();
  hal_.WriteTorques(tau.x(), tau.y());
  tau_ = tau;
  saturated_ = saturated;

  const DeviceState before = state_;
  if (fault != FaultCause::kNone) {
    if (fault == FaultCause::kWatchdog) ++counters_.watchdog_trips;
    state_ = DeviceState::kFaulted;
    fault_ = fault;
    homed_ = false;
    idle_countdown_ = 0;  // the reading that faulted goes out at once
  }
  const TelemetrySample sample = MakeSample(reading_, x, action, command, tau, Flags());
  if (before == DeviceState::kRunning) {
    // Sample k of the episode, also when tick k faulted (then it is the last).
    ++tick_;
    record_.Append(sample, now);
    AddTelemetry(sample, now, tick_);
    if (fault != FaultCause::kNone) {
      EndEpisode(fault == FaultCause::kWatchdog ? EpisodeResult::kAborted
                                                : EpisodeResult::kFailed,
                 fault);
    } else if (tick_ >= episode_ticks_) {
      EndEpisode(EpisodeResult::kCompleted, FaultCause::kNone);
      HoldHere();
      state_ = DeviceState::kReady;
    }
  } else if (before == DeviceState::kHoming && fault == FaultCause::kNone) {
    AddTelemetry(sample, now, 0);
    const Eigen::Vector2d home = device_plant_.HomeAngles();
    const bool at_home = std::abs(reading_.q1 - home.x()) <= config_.home_tolerance &&
                         std::abs(reading_.q2 - home.y()) <= config_.home_tolerance &&
                         std::abs(reading_.q1_dot) <= config_.home_rate_tolerance &&
                         std::abs(reading_.q2_dot) <= config_.home_rate_tolerance;
    if (arrived && at_home) {
      FlushTelemetry();
      homed_ = true;
      state_ = DeviceState::kReady;
    }
  } else {
    // idle, ready, faulted, e-stopped (and homing's faulting tick): 25 frames/s of one sample.
    if (idle_countdown_ == 0) {
      FlushTelemetry();
      AddTelemetry(sample, now, 0);
      FlushTelemetry();
      const int period = config_.limits.control_rate_hz / config_.idle_telemetry_hz;
      idle_countdown_ = period > 1 ? static_cast<std::uint32_t>(period - 1) : 0;
    } else {
      --idle_countdown_;
    }
  }
  if (silent) ExpireSession();
  ServeResend();

  const std::uint64_t heartbeat_us = static_cast<std::uint64_t>(config_.heartbeat_ms) * 1000;
  if (session_live_ && now - last_heartbeat_us_ >= heartbeat_us) SendHeartbeat(now);
}

// ---- What the device sends ------------------------------------------------------------------

bool DeviceCore::MotorsOn() const {
  return state_ == DeviceState::kReady || state_ == DeviceState::kHoming ||
         state_ == DeviceState::kRunning;
}

std::uint16_t DeviceCore::Flags() const {
  std::uint16_t flags = 0;
  if (MotorsOn()) flags |= kFlagMotorsEnabled;
  if (homed_) flags |= kFlagHomed;
  if (gains_set_) flags |= kFlagGainsSet;
  if (saturated_) flags |= kFlagTorqueSaturated;
  if (tau_.x() == 0.0 && tau_.y() == 0.0) flags |= kFlagTorqueZero;
  if (session_live_) flags |= kFlagSessionActive;
  return flags;
}

void DeviceCore::AddTelemetry(const TelemetrySample& sample, std::uint64_t time_us,
                              std::uint32_t tick) {
  if (pack_.count == 0) {
    pack_.device_time_us = time_us;
    pack_.episode_id = tick > 0 ? episode_id_ : 0;
    pack_.first_tick = tick;
    pack_.state = tick > 0 ? DeviceState::kRunning : state_;
  }
  pack_.samples[pack_.count++] = sample;
  if (pack_.count >= SamplesPerFrame(config_.limits)) FlushTelemetry();
}

void DeviceCore::FlushTelemetry() {
  if (pack_.count > 0 && session_live_) Send(session_peer_, pack_);
  pack_.count = 0;
}

void DeviceCore::ServeResend() {
  if (resend_count_ == 0 || !session_live_) return;
  ResendRange& range = resends_[resend_head_];
  const std::uint32_t per_frame = static_cast<std::uint32_t>(SamplesPerFrame(config_.limits));
  const std::uint32_t n = range.count < per_frame ? range.count : per_frame;
  Telemetry telemetry;
  telemetry.device_time_us = record_.time_us(range.first);
  telemetry.episode_id = record_.episode_id();
  telemetry.first_tick = range.first;
  telemetry.state = DeviceState::kRunning;  // the state the samples were recorded in
  telemetry.count = static_cast<std::uint8_t>(n);
  for (std::uint32_t k = 0; k < n; ++k) telemetry.samples[k] = record_.sample(range.first + k);
  Send(session_peer_, telemetry);
  range.first += n;
  range.count -= n;
  if (range.count == 0) {
    resend_head_ = (resend_head_ + 1) % kMaxPendingResends;
    --resend_count_;
  }
}

void DeviceCore::SendHeartbeat(std::uint64_t now) {
  Heartbeat heartbeat;
  heartbeat.sender_time_us = now;
  heartbeat.echo_time_us = host_time_us_;
  heartbeat.state = state_;
  heartbeat.fault = fault_;
  heartbeat.flags = Flags();
  Send(session_peer_, heartbeat);
  last_heartbeat_us_ = now;
}

void DeviceCore::SendStatus() {
  const DecoderCounters& d = decoder_.counters();
  Status status;
  status.state = state_;
  status.fault = fault_;
  status.flags = Flags();
  status.episode_id = episode_id_;
  status.frames_received = static_cast<std::uint32_t>(counters_.frames_accepted);
  status.crc_errors = static_cast<std::uint32_t>(d.crc_errors);
  status.dropped_frames = static_cast<std::uint32_t>(
      counters_.frames_wrong_session + counters_.frames_replayed + counters_.frames_malformed +
      d.bad_version + d.unknown_type + d.truncated + d.oversized);
  status.watchdog_trips = static_cast<std::uint32_t>(counters_.watchdog_trips);
  status.q1 = static_cast<float>(reading_.q1);
  status.q2 = static_cast<float>(reading_.q2);
  Send(session_peer_, status);
}

void DeviceCore::SendAck(const Frame& frame, AckResult result) {
  if (result != AckResult::kOk) ++counters_.commands_refused;
  Ack ack;
  ack.acked_sequence = frame.header.sequence;
  ack.acked_type = frame.header.type;
  ack.result = result;
  ack.state = state_;
  ack.flags = Flags();
  Send(session_peer_, ack);
}

void DeviceCore::SendError(PeerId peer, ErrorCode code, std::uint32_t related_sequence,
                           bool limited) {
  if (limited) {
    // One per 100 ms (PROTOCOL.md 6): a flood of foreign frames gets no flood of answers.
    constexpr std::uint64_t kErrorIntervalUs = 100000;
    const std::uint64_t now = hal_.NowMicroseconds();
    if (error_sent_ && now - last_error_us_ < kErrorIntervalUs) {
      ++counters_.errors_suppressed;
      return;
    }
    error_sent_ = true;
    last_error_us_ = now;
  }
  Error error;
  error.code = code;
  error.related_sequence = related_sequence;
  Send(peer, error, false);
}

template <typename T>
void DeviceCore::Send(PeerId peer, const T& message, bool in_session) {
  if (in_session && !session_live_) return;  // nobody to send it to
  const std::uint32_t session = in_session ? session_id_ : 0;
  const std::uint32_t sequence = in_session ? ++tx_sequence_ : 0;
  SendEncoded(peer, EncodeMessage(message, session, sequence, tx_, sizeof tx_));
}

void DeviceCore::SendEncoded(PeerId peer, std::size_t size) {
  if (size > 0 && hal_.SendBytes(peer, tx_, size)) {
    ++counters_.frames_sent;
  } else {
    ++counters_.send_failures;
  }
}

// ---- Accessors ------------------------------------------------------------------------------

DeviceState DeviceCore::state() const { return state_; }
FaultCause DeviceCore::fault() const { return fault_; }
std::uint32_t DeviceCore::session_id() const { return session_live_ ? session_id_ : 0; }
PeerId DeviceCore::session_peer() const { return session_live_ ? session_peer_ : 0; }
const DeviceCounters& DeviceCore::counters() const { return counters_; }
const DecoderCounters& DeviceCore::decoder_counters() const { return decoder_.counters(); }
double DeviceCore::last_tau1() const { return tau_.x(); }
double DeviceCore::last_tau2() const { return tau_.y(); }

}  // namespace bps::link
