// The device core: the session and frame rules, the command handlers and the 1 kHz tick
// (device_core.h gives the behaviour; this file follows it in the same order).

#include "link/device/device_core.h"

#include <cmath>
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

TelemetrySample MakeSample(const EncoderReading& reading, const Eigen::Vector2d& x,
                           const Eigen::Vector2d& action, const Eigen::Vector2d& command,
                           const Eigen::Vector2d& tau, std::uint16_t flags) {
  TelemetrySample s;
  s.q1 = static_cast<float>(reading.q1);
  s.q2 = static_cast<float>(reading.q2);
  s.q1_dot = static_cast<float>(reading.q1_dot);
  s.q2_dot = static_cast<float>(reading.q2_dot);
  s.x = static_cast<float>(x.x());
  s.y = static_cast<float>(x.y());
  s.a_x = static_cast<float>(action.x());
  s.a_y = static_cast<float>(action.y());
  s.tau_cmd1 = static_cast<float>(command.x());
  s.tau_cmd2 = static_cast<float>(command.y());
  s.tau1 = static_cast<float>(tau.x());
  s.tau2 = static_cast<float>(tau.y());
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
    SendError(peer, ErrorCode::kBusy, sequence);
    return;
  }
  if (!session_live_ || frame.header.session_id != session_id_) {
    ++counters_.frames_wrong_session;
    SendError(peer, ErrorCode::kNoSession, sequence);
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
    SendError(peer, ErrorCode::kMalformed, frame.header.sequence);
    return;
  }
  if (session_live_ && peer != session_peer_) {
    ++counters_.frames_wrong_session;
    SendError(peer, ErrorCode::kBusy, frame.header.sequence);
    return;
  }
  if (session_live_ && hello.client_nonce == session_nonce_) {
    // The same Hello again (our reply was lost, or the line duplicated it): the same answer,
    // and no new session (a replayed Hello must not reset the host's session).
    Send(peer, hello_reply_, false);
    return;
  }
  if (session_live_ && state_ == DeviceState::kRunning) {
    // A new session from the same host: the old session's episode is nobody's any more.
    EndEpisode(EpisodeResult::kAborted, FaultCause::kNone);
    HoldHere();
    state_ = DeviceState::kReady;
  }
  const std::uint32_t previous = session_id_;
  std::uint64_t counter = counters_.sessions_opened;
  do {
    session_id_ = static_cast<std::uint32_t>(
        Mix(session_salt_ ^ Mix(hal_.NowMicroseconds() + (++counter << 20))));
  } while (session_id_ == 0 || session_id_ == previous);
  session_live_ = true;
  session_peer_ = peer;
  session_nonce_ = hello.client_nonce;
  host_sequence_.Reset();
  host_sequence_.Classify(frame.header.sequence);
  tx_sequence_ = 0;
  pack_.count = 0;
  last_valid_us_ = hal_.NowMicroseconds();
  // The first heartbeat goes out at the next tick.
  last_heartbeat_us_ = last_valid_us_ - static_cast<std::uint64_t>(config_.heartbeat_ms) * 1000;
  host_time_us_ = 0;
  ++counters_.sessions_opened;
  ++counters_.frames_accepted;
  hello_reply_.session_id = session_id_;
  hello_reply_.client_nonce = hello.client_nonce;
  Send(peer, hello_reply_, false);
}

// ---- Commands -------------------------------------------------------------------------------

void DeviceCore::OnCommand(const Frame& frame) {
  const MessageType type = frame.header.type;
  // Decodes the payload; a malformed one is answered with Error{kMalformed} and does not feed
  // the watchdog. A well-formed frame feeds it.
  auto malformed = [&] {
    ++counters_.frames_malformed;
    SendError(session_peer_, ErrorCode::kMalformed, frame.header.sequence);
  };
  auto accept = [&] {
    ++counters_.frames_accepted;
    last_valid_us_ = hal_.NowMicroseconds();
  };
  const bool empty = frame.header.payload_size == 0;
  switch (type) {
    case MessageType::kHeartbeat: {
      Heartbeat heartbeat;
      if (!DecodeMessage(frame, &heartbeat)) return malformed();
      accept();
      host_time_us_ = heartbeat.sender_time_us;
      return;
    }
    case MessageType::kStatusRequest:
      if (!empty) return malformed();
      accept();
      SendStatus();
      return;
    case MessageType::kEmergencyStop: {
      if (!empty) return malformed();
      accept();
      const bool was_running = state_ == DeviceState::kRunning;
      // Torques zero before anything else, then the Ack that says so.
      hal_.WriteTorques(0.0, 0.0);
      tau_ = Eigen::Vector2d::Zero();
      saturated_ = false;
      state_ = DeviceState::kEStopped;
      fault_ = FaultCause::kEmergencyStop;
      homed_ = false;
      idle_countdown_ = 0;
      SendAck(frame, AckResult::kOk);
      if (was_running) EndEpisode(EpisodeResult::kAborted, FaultCause::kEmergencyStop);
      return;
    }
    case MessageType::kClearFault: {
      if (!empty) return malformed();
      accept();
      const bool allowed = state_ == DeviceState::kFaulted || state_ == DeviceState::kEStopped;
      if (allowed) {
        state_ = DeviceState::kIdle;
        fault_ = FaultCause::kNone;
      }
      SendAck(frame, allowed ? AckResult::kOk : AckResult::kWrongState);
      return;
    }
    case MessageType::kEnable: {
      if (!empty) return malformed();
      accept();
      const bool allowed = state_ == DeviceState::kIdle;
      if (allowed) {
        reading_ = hal_.ReadEncoders();
        HoldHere();
        homed_ = false;
        state_ = DeviceState::kReady;
      }
      SendAck(frame, allowed ? AckResult::kOk : AckResult::kWrongState);
      return;
    }
    case MessageType::kHome: {
      if (!empty) return malformed();
      accept();
      const bool allowed = state_ == DeviceState::kReady;
      if (allowed) {
        homed_ = false;
        state_ = DeviceState::kHoming;
      }
      SendAck(frame, allowed ? AckResult::kOk : AckResult::kWrongState);
      return;
    }
    case MessageType::kDisable: {
      if (!empty) return malformed();
      accept();
      const bool allowed = MotorsOn();
      if (allowed) {
        if (state_ == DeviceState::kRunning) {
          EndEpisode(EpisodeResult::kStopped, FaultCause::kDisabled);
        }
        hal_.WriteTorques(0.0, 0.0);
        tau_ = Eigen::Vector2d::Zero();
        saturated_ = false;
        homed_ = false;
        state_ = DeviceState::kIdle;
      }
      SendAck(frame, allowed ? AckResult::kOk : AckResult::kWrongState);
      return;
    }
    case MessageType::kSetGains: {
      SetGains gains;
      if (!DecodeMessage(frame, &gains)) return malformed();
      accept();
      SendAck(frame, OnSetGains(gains));
      return;
    }
    case MessageType::kStartEpisode: {
      StartEpisode start;
      if (!DecodeMessage(frame, &start)) return malformed();
      accept();
      SendAck(frame, OnStartEpisode(start));
      return;
    }
    case MessageType::kStopEpisode: {
      StopEpisode stop;
      if (!DecodeMessage(frame, &stop)) return malformed();
      accept();
      SendAck(frame, OnStopEpisode(stop));
      return;
    }
    case MessageType::kResendTelemetry: {
      ResendTelemetry resend;
      if (!DecodeMessage(frame, &resend)) return malformed();
      accept();
      const bool held = record_.episode_id() != 0 && resend.episode_id == record_.episode_id() &&
                        record_.Holds(resend.first_tick, resend.count);
      SendAck(frame, held ? AckResult::kOk : AckResult::kBadArgument);
      if (held) SendRecorded(resend.first_tick, resend.count);
      return;
    }
    default:
      // A device -> host type (or Hello, handled before): not a command.
      return malformed();
  }
}

AckResult DeviceCore::OnSetGains(const SetGains& gains) {
  if (state_ != DeviceState::kIdle && state_ != DeviceState::kReady &&
      state_ != DeviceState::kHoming) {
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
  if (state_ != DeviceState::kReady || !homed_ || !gains_set_) return AckResult::kWrongState;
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
  if (start.episode_id == 0 || start.episode_id == record_.episode_id() || start.ticks < 1 ||
      start.ticks > record_.capacity() || !reference_ok) {
    return AckResult::kBadArgument;
  }
  FlushTelemetry();
  controller_.Start(config_.plant, gains_, r, start.noise_seed);
  record_.Start(start.episode_id);
  episode_id_ = start.episode_id;
  episode_ticks_ = start.ticks;
  tick_ = 0;
  state_ = DeviceState::kRunning;
  return AckResult::kOk;
}

AckResult DeviceCore::OnStopEpisode(const StopEpisode& stop) {
  if (state_ != DeviceState::kRunning) return AckResult::kWrongState;
  if (stop.episode_id != episode_id_) return AckResult::kBadArgument;
  EndEpisode(EpisodeResult::kStopped, FaultCause::kHostStop);
  HoldHere();
  state_ = DeviceState::kReady;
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
  hal_.WriteTorques(0.0, 0.0);
  tau_ = Eigen::Vector2d::Zero();
  saturated_ = false;
  if (state_ == DeviceState::kRunning) {
    EndEpisode(cause == FaultCause::kWatchdog ? EpisodeResult::kAborted : EpisodeResult::kFailed,
               cause);
  }
  FlushTelemetry();
  state_ = DeviceState::kFaulted;
  fault_ = cause;
  homed_ = false;
  idle_countdown_ = 0;  // the reading that faulted goes out at once
}

void DeviceCore::ExpireSession() {
  pack_.count = 0;
  session_live_ = false;
  ++counters_.sessions_expired;
}

void DeviceCore::HoldHere() { hold_target_ = Eigen::Vector2d(reading_.q1, reading_.q2); }

// ---- The tick -------------------------------------------------------------------------------

void DeviceCore::Tick() {
  const std::uint64_t now = hal_.NowMicroseconds();
  ++counters_.ticks;
  const std::uint64_t watchdog_us = static_cast<std::uint64_t>(config_.limits.watchdog_ms) * 1000;
  if (session_live_ && now >= last_valid_us_ && now - last_valid_us_ >= watchdog_us) {
    if (MotorsOn()) {
      ++counters_.watchdog_trips;
      Fault(FaultCause::kWatchdog);
    }
    ExpireSession();
  }

  reading_ = hal_.ReadEncoders();
  Eigen::Vector2d x;
  const FaultCause check =
      CheckReading(config_.plant.geometry, config_.plant.singularity_margin, config_.limits,
                   reading_, &x);
  if (MotorsOn() && check != FaultCause::kNone) Fault(check);

  Eigen::Vector2d command = Eigen::Vector2d::Zero(), action = Eigen::Vector2d::Zero();
  bool arrived = false;
  switch (state_) {
    case DeviceState::kRunning:
      command = controller_.Command(reading_, tick_ + 1, &action);
      break;
    case DeviceState::kHoming:
      arrived = RampTarget(device_plant_.HomeAngles(),
                           config_.homing_speed / config_.limits.control_rate_hz, &hold_target_);
      command = HoldTorque(config_.hold_kp, config_.hold_kd, hold_target_, reading_);
      break;
    case DeviceState::kReady:
      command = HoldTorque(config_.hold_kp, config_.hold_kd, hold_target_, reading_);
      break;
    default:
      break;
  }
  if (MotorsOn() && !(Finite(command.x()) && Finite(command.y()))) {
    // Finite readings and gains can still overflow (huge gains): never guess a torque.
    Fault(FaultCause::kSensor);
    command = action = Eigen::Vector2d::Zero();
  }
  bool saturated = false;
  const Eigen::Vector2d tau = MotorsOn()
                                  ? LimitTorque(command, config_.limits.torque_limit, &saturated)
                                  : Eigen::Vector2d::Zero();
  hal_.WriteTorques(tau.x(), tau.y());
  tau_ = tau;
  saturated_ = saturated;

  const TelemetrySample sample = MakeSample(reading_, x, action, command, tau, Flags());
  switch (state_) {
    case DeviceState::kRunning:
      ++tick_;
      record_.Append(sample, now);
      AddTelemetry(sample, now, tick_);
      if (tick_ >= episode_ticks_) {
        EndEpisode(EpisodeResult::kCompleted, FaultCause::kNone);
        HoldHere();
        state_ = DeviceState::kReady;
      }
      break;
    case DeviceState::kHoming: {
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
      break;
    }
    default:
      if (idle_countdown_ == 0) {
        FlushTelemetry();
        AddTelemetry(sample, now, 0);
        FlushTelemetry();
        const int period = config_.limits.control_rate_hz / config_.idle_telemetry_hz;
        idle_countdown_ = period > 1 ? static_cast<std::uint32_t>(period - 1) : 0;
      } else {
        --idle_countdown_;
      }
      break;
  }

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
    pack_.state = state_;
  }
  pack_.samples[pack_.count++] = sample;
  if (pack_.count >= SamplesPerFrame(config_.limits)) FlushTelemetry();
}

void DeviceCore::FlushTelemetry() {
  if (pack_.count > 0 && session_live_) Send(session_peer_, pack_);
  pack_.count = 0;
}

void DeviceCore::SendRecorded(std::uint32_t first_tick, std::uint32_t count) {
  Telemetry telemetry;
  telemetry.episode_id = record_.episode_id();
  telemetry.state = DeviceState::kRunning;  // the state the samples were recorded in
  while (count > 0) {
    const std::uint32_t n =
        count < static_cast<std::uint32_t>(kMaxSamplesPerTelemetry) ? count
                                                                    : kMaxSamplesPerTelemetry;
    telemetry.device_time_us = record_.time_us(first_tick);
    telemetry.first_tick = first_tick;
    telemetry.count = static_cast<std::uint8_t>(n);
    for (std::uint32_t k = 0; k < n; ++k) telemetry.samples[k] = record_.sample(first_tick + k);
    Send(session_peer_, telemetry);
    first_tick += n;
    count -= n;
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

void DeviceCore::SendError(PeerId peer, ErrorCode code, std::uint32_t related_sequence) {
  Error error;
  error.code = code;
  error.related_sequence = related_sequence;
  Send(peer, error, false);
}

template <typename T>
void DeviceCore::Send(PeerId peer, const T& message, bool in_session) {
  if (in_session && !session_live_) return;  // nobody to send it to
  const std::uint32_t session = in_session ? session_id_ : 0;
  const std::uint32_t sequence = in_session ? ++tx_sequence_ : ++unsessioned_sequence_;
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
