#pragma once
// The device core's test rig: a fake HAL whose clock the test advances (1000 us per tick) and
// whose encoders read a simulated pantograph stepped with the torques the core wrote, and a
// host that encodes frames for the core and decodes what the core sent back.

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "link/device/device_core.h"
#include "link/protocol/frame.h"
#include "link/protocol/payload_codec.h"
#include "plants/pantograph/pantograph.h"

namespace bps::link::testing {

using Bytes = std::vector<std::uint8_t>;

// What the core did in one Tick: the reading it got and the torques it wrote.
struct TickLog {
  std::uint64_t time_us = 0;
  EncoderReading reading;
  double tau1 = 0.0, tau2 = 0.0;
  int writes = 0;  // WriteTorques calls in the tick (1 expected)
  DeviceState state_after = DeviceState::kIdle;
};

// One thing the core did through the HAL, in order (for "zero torques before the Ack").
struct HalEvent {
  enum Kind { kWrite, kSend } kind;
  double tau1 = 0.0, tau2 = 0.0;  // kWrite
  PeerId peer = 0;                // kSend
};

class FakeHal final : public DeviceHal {
 public:
  // The simulated robot: `plant` parameters (the torques are applied as written: the plant's
  // own law is not used), starting at rest at joint angles q0.
  FakeHal(const PantographParameters& plant, const Eigen::Vector2d& q0)
      : plant_(plant), q_(q0), w_(Eigen::Vector2d::Zero()) {}

  EncoderReading ReadEncoders() override {
    ++reads;
    EncoderReading r;
    r.q1 = q_.x();
    r.q2 = q_.y();
    r.q1_dot = w_.x();
    r.q2_dot = w_.y();
    last_read = encoder_override ? *encoder_override : r;
    return last_read;
  }
  void WriteTorques(double tau1, double tau2) override {
    tau_ = {tau1, tau2};
    ++writes;
    events.push_back({HalEvent::kWrite, tau1, tau2, 0});
  }
  std::uint64_t NowMicroseconds() override { return now; }
  bool SendBytes(PeerId peer, const std::uint8_t* data, std::size_t size) override {
    if (refuse_sends) return false;
    Bytes& box = outbox[peer];
    box.insert(box.end(), data, data + size);
    events.push_back({HalEvent::kSend, 0.0, 0.0, peer});
    return true;
  }

  // One control period of the simulated robot under the torques last written (zero-order
  // hold), classical RK4 on the plant's equation of motion.
  void StepPlant() {
    const double h = plant_.dt();
    auto f = [&](const Eigen::Vector2d& q, const Eigen::Vector2d& w) {
      return plant_.JointAcceleration(q.x(), q.y(), w.x(), w.y(), tau_);
    };
    const Eigen::Vector2d k1q = w_, k1w = f(q_, w_);
    const Eigen::Vector2d k2q = w_ + 0.5 * h * k1w, k2w = f(q_ + 0.5 * h * k1q, k2q);
    const Eigen::Vector2d k3q = w_ + 0.5 * h * k2w, k3w = f(q_ + 0.5 * h * k2q, k3q);
    const Eigen::Vector2d k4q = w_ + h * k3w, k4w = f(q_ + h * k3q, k4q);
    q_ += h / 6.0 * (k1q + 2.0 * (k2q + k3q) + k4q);
    w_ += h / 6.0 * (k1w + 2.0 * (k2w + k3w) + k4w);
  }

  const Eigen::Vector2d& q() const { return q_; }
  const Eigen::Vector2d& q_dot() const { return w_; }
  const Eigen::Vector2d& tau() const { return tau_; }
  void SetJoints(const Eigen::Vector2d& q, const Eigen::Vector2d& w) {
    q_ = q;
    w_ = w;
  }

  std::uint64_t now = 1'000'000;  // us; not 0, so that "time 0" bugs show
  std::optional<EncoderReading> encoder_override;  // replaces the simulated robot's joints
  EncoderReading last_read;
  bool refuse_sends = false;
  int reads = 0, writes = 0;
  std::map<PeerId, Bytes> outbox;
  std::vector<HalEvent> events;

 private:
  PantographPlant plant_;
  Eigen::Vector2d q_, w_;
  Eigen::Vector2d tau_ = Eigen::Vector2d::Zero();
};

// A frame the core sent, with its payload copied out of the decoder.
struct Received {
  FrameHeader header;
  Bytes payload;
  template <typename T>
  bool As(T* message) const {
    Frame frame;
    frame.header = header;
    frame.payload = payload.data();
    return DecodeMessage(frame, message);
  }
};

// The host side of one peer: sequence numbers, the session id, and decoding of the replies.
class TestHost {
 public:
  TestHost(DeviceCore& core, FakeHal& hal, PeerId peer) : core_(core), hal_(hal), peer_(peer) {}

  // Encodes `message` with the host's session id and next sequence number and feeds it.
  template <typename T>
  Bytes Encode(const T& message) {
    Bytes out(kMaxFrameSize);
    out.resize(EncodeMessage(message, session, ++sequence, out.data(), out.size()));
    return out;
  }
  Bytes EncodeEmpty(MessageType type) {
    Bytes out(kMaxFrameSize);
    out.resize(EncodeEmptyMessage(type, session, ++sequence, out.data(), out.size()));
    return out;
  }
  void Feed(const Bytes& bytes) {
    core_.OnBytes(peer_, bytes.data(), bytes.size());
    core_.OnDatagramEnd(peer_);
  }
  template <typename T>
  void Send(const T& message) {
    Feed(Encode(message));
  }
  void SendEmpty(MessageType type) { Feed(EncodeEmpty(type)); }

  // Everything the core sent to this peer since the last call, decoded (and kept in history).
  std::vector<Received> Drain() {
    Bytes& box = hal_.outbox[peer_];
    std::vector<Received> frames;
    // In pieces of at most kMaxFrameSize, draining after each (frame.h: then nothing is lost).
    for (std::size_t pos = 0; pos < box.size(); pos += kMaxFrameSize) {
      decoder_.Feed(box.data() + pos, std::min(kMaxFrameSize, box.size() - pos));
      Frame frame;
      while (decoder_.Next(&frame)) {
        frames.push_back(
            {frame.header, Bytes(frame.payload, frame.payload + frame.header.payload_size)});
      }
    }
    box.clear();
    history.insert(history.end(), frames.begin(), frames.end());
    return frames;
  }

  // Hello with `nonce`; on a HelloReply, takes its session id. Returns the reply (or nullopt).
  std::optional<HelloReply> Handshake(std::uint32_t nonce) {
    Drain();
    const std::uint32_t saved = session;
    // Hello travels outside the session: session id 0 and sequence 0 (PROTOCOL.md 6).
    Hello hello;
    hello.client_nonce = nonce;
    Bytes frame(kMaxFrameSize);
    frame.resize(EncodeMessage(hello, 0, 0, frame.data(), frame.size()));
    Feed(frame);
    sequence = 0;
    for (const Received& r : Drain()) {
      HelloReply reply;
      if (r.As(&reply)) {
        session = reply.session_id;
        return reply;
      }
    }
    session = saved;
    return std::nullopt;
  }

  // Sends a command and returns the Ack the core answered it with (nullopt if none); the other
  // frames received with it are in `others`.
  template <typename T>
  std::optional<Ack> Command(const T& message) {
    Drain();
    Send(message);
    return LastAck();
  }
  std::optional<Ack> CommandEmpty(MessageType type) {
    Drain();
    SendEmpty(type);
    return LastAck();
  }

  std::uint32_t session = 0;
  std::uint32_t sequence = 0;
  std::vector<Received> others;
  std::vector<Received> history;  // every frame Drain ever decoded, in order

 private:
  std::optional<Ack> LastAck() {
    std::optional<Ack> found;
    others.clear();
    for (const Received& r : Drain()) {
      Ack ack;
      if (r.As(&ack) && ack.acked_sequence == sequence) {
        found = ack;
      } else {
        others.push_back(r);
      }
    }
    return found;
  }

  DeviceCore& core_;
  FakeHal& hal_;
  PeerId peer_;
  StreamDecoder decoder_;
};

// The thesis pantograph as the device's model and as the simulated robot.
inline PantographParameters RigPlant() { return PantographParameters{}; }

inline DeviceConfig RigConfig() {
  DeviceConfig config;
  config.plant = RigPlant();
  return config;
}

// Near home, inside the box: the robot rests off home, so that homing has work to do.
inline Eigen::Vector2d RigStart() {
  const PantographPlant plant(RigPlant());
  return plant.HomeAngles() + Eigen::Vector2d(0.05, -0.04);
}

inline constexpr PeerId kHostPeer = 7;
inline constexpr PeerId kOtherPeer = 9;

// The device core with a fake robot and one host.
struct Rig {
  explicit Rig(const DeviceConfig& config = RigConfig(), Eigen::Vector2d start = RigStart())
      : hal(config.plant, start), core(config, hal), host(core, hal, kHostPeer) {}

  // One control period: the core ticks at hal.now, the robot moves over dt, the clock advances.
  TickLog Tick() {
    const int writes_before = hal.writes;
    TickLog log;
    log.time_us = hal.now;
    core.Tick();
    log.reading = hal.last_read;
    log.tau1 = hal.tau().x();
    log.tau2 = hal.tau().y();
    log.writes = hal.writes - writes_before;
    log.state_after = core.state();
    hal.StepPlant();
    hal.now += 1000;
    return log;
  }
  // n ticks; the host sends a heartbeat every 20 ticks when `heartbeats` (design: 20 ms).
  std::vector<TickLog> Run(int n, bool heartbeats = true) {
    std::vector<TickLog> logs;
    for (int i = 0; i < n; ++i) {
      if (heartbeats && ticks_++ % 20 == 0) Heartbeat();
      logs.push_back(Tick());
    }
    return logs;
  }
  void Heartbeat() {
    link::Heartbeat hb;
    hb.sender_time_us = hal.now;
    host.Send(hb);
  }
  // Runs until the core is in `state` or `limit` ticks passed; true if it got there.
  bool RunUntil(DeviceState state, int limit) {
    for (int i = 0; i < limit; ++i) {
      if (core.state() == state) return true;
      Run(1);
    }
    return core.state() == state;
  }

  // Handshake, Enable, Home until homed; false if a step failed.
  bool ToReady(bool home = true) {
    if (!host.Handshake(42)) return false;
    const auto enable = host.CommandEmpty(MessageType::kEnable);
    if (!enable || enable->result != AckResult::kOk) return false;
    if (!home) return true;
    const auto homing = host.CommandEmpty(MessageType::kHome);
    if (!homing || homing->result != AckResult::kOk) return false;
    // Homing ramps 0.05 rad at 0.5 rad/s (100 ms) and settles: 3 s is ample.
    return RunUntil(DeviceState::kReady, 3000) && (Flags() & kFlagHomed) != 0;
  }

  std::uint16_t Flags() {
    host.Drain();
    host.SendEmpty(MessageType::kStatusRequest);
    for (const Received& r : host.Drain()) {
      Status status;
      if (r.As(&status)) return status.flags;
    }
    return 0;
  }

  FakeHal hal;
  DeviceCore core;
  TestHost host;

 private:
  int ticks_ = 0;
};

inline SetGains ModerateGains(ControlLaw law = ControlLaw::kPlainPd) {
  SetGains g;
  g.law = law;
  if (law == ControlLaw::kPlainPd) {
    // N/m and N s/m: a stiff but unsaturated task-space spring for the 20 mm circle.
    g.kp_x = g.kp_y = 300.0;
    g.kd_x = g.kd_y = 5.0;
    g.noise_sd = 0.5;  // N
  } else {
    // 1/s^2 and 1/s: omega = 30 rad/s, critically damped.
    g.kp_x = g.kp_y = 900.0;
    g.kd_x = g.kd_y = 60.0;
    g.noise_sd = 2.0;  // m/s^2
  }
  return g;
}

inline StartEpisode EpisodeOf(std::uint32_t id, std::uint32_t ticks, std::uint64_t seed = 5) {
  StartEpisode start;
  start.episode_id = id;
  start.ticks = ticks;
  start.noise_seed = seed;
  return start;
}

// All telemetry samples received, with the first_tick of their frame.
struct ReceivedSample {
  std::uint32_t episode_id = 0;
  std::uint32_t tick = 0;
  TelemetrySample sample;
};

inline std::vector<ReceivedSample> TelemetryIn(const std::vector<Received>& frames) {
  std::vector<ReceivedSample> out;
  for (const Received& r : frames) {
    Telemetry t;
    if (!r.As(&t)) continue;
    for (int k = 0; k < t.count; ++k) {
      out.push_back({t.episode_id, t.first_tick == 0 ? 0 : t.first_tick + k, t.samples[k]});
    }
  }
  return out;
}

template <typename T>
std::vector<T> MessagesIn(const std::vector<Received>& frames) {
  std::vector<T> out;
  for (const Received& r : frames) {
    T m;
    if (r.As(&m)) out.push_back(m);
  }
  return out;
}

}  // namespace bps::link::testing
