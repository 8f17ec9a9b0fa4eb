#include "link/protocol/payload_codec.h"

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>

namespace bps::link {
namespace {

static_assert(std::numeric_limits<double>::is_iec559 && sizeof(double) == 8,
              "the link sends doubles as IEEE-754 binary64");
static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4,
              "the link sends floats as IEEE-754 binary32");

// Little-endian writes into a buffer of known capacity; a write past the end sets `ok` to
// false and writes nothing, so Encode* check once at the end.
class Writer {
 public:
  Writer(std::uint8_t* out, std::size_t capacity) : out_(out), capacity_(out ? capacity : 0) {}
  void U8(std::uint8_t v) { Bytes(&v, 1); }
  void U16(std::uint16_t v) { Unsigned(v, 2); }
  void U32(std::uint32_t v) { Unsigned(v, 4); }
  void U64(std::uint64_t v) { Unsigned(v, 8); }
  void F32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    U32(bits);
  }
  void F64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    U64(bits);
  }
  void Bytes(const void* data, std::size_t size) {
    if (!ok_ || size > capacity_ - size_) {
      ok_ = false;
      return;
    }
    std::memcpy(out_ + size_, data, size);
    size_ += size;
  }
  std::size_t Finish() const { return ok_ ? size_ : 0; }

 private:
  void Unsigned(std::uint64_t v, int bytes) {
    std::uint8_t b[8];
    for (int i = 0; i < bytes; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
    Bytes(b, static_cast<std::size_t>(bytes));
  }
  std::uint8_t* out_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  bool ok_ = true;
};

// Little-endian reads with validation; any failure sticks, and Done() also demands that every
// byte was read (a payload must have exactly its layout's size).
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(data ? size : 0) {}
  std::uint8_t U8() { return static_cast<std::uint8_t>(Unsigned(1)); }
  std::uint16_t U16() { return static_cast<std::uint16_t>(Unsigned(2)); }
  std::uint32_t U32() { return static_cast<std::uint32_t>(Unsigned(4)); }
  std::uint64_t U64() { return Unsigned(8); }
  float F32() {
    const std::uint32_t bits = U32();
    float v;
    std::memcpy(&v, &bits, 4);
    if (!std::isfinite(v)) ok_ = false;
    return v;
  }
  double F64() {
    const std::uint64_t bits = U64();
    double v;
    std::memcpy(&v, &bits, 8);
    if (!std::isfinite(v)) ok_ = false;
    return v;
  }
  void Bytes(void* out, std::size_t size) {
    if (!Take(size)) {
      std::memset(out, 0, size);
      return;
    }
    std::memcpy(out, data_ + pos_ - size, size);
  }
  /// An enum stored as one byte, valid if its value is in [lo, hi].
  template <typename E>
  E Enum(std::uint8_t lo, std::uint8_t hi) {
    const std::uint8_t v = U8();
    if (v < lo || v > hi) ok_ = false;
    return static_cast<E>(v);
  }
  void Fail() { ok_ = false; }
  bool Done() const { return ok_ && pos_ == size_; }

 private:
  bool Take(std::size_t n) {
    if (!ok_ || n > size_ - pos_) {
      ok_ = false;
      return false;
    }
    pos_ += n;
    return true;
  }
  std::uint64_t Unsigned(int bytes) {
    if (!Take(static_cast<std::size_t>(bytes))) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) {
      v |= static_cast<std::uint64_t>(data_[pos_ - static_cast<std::size_t>(bytes) +
                                            static_cast<std::size_t>(i)])
           << (8 * i);
    }
    return v;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

DeviceState ReadState(Reader& r) { return r.Enum<DeviceState>(0, 5); }
FaultCause ReadCause(Reader& r) { return r.Enum<FaultCause>(0, 7); }

constexpr std::size_t kDeviceNameSize = sizeof(HelloReply::device_name);

// A device name is printable ASCII, NUL-padded, with at least one NUL (so the struct's array
// is always a C string).
bool ValidDeviceName(const char* name) {
  std::size_t length = 0;
  while (length < kDeviceNameSize && name[length] != '\0') {
    const unsigned char c = static_cast<unsigned char>(name[length]);
    if (c < 0x20 || c > 0x7E) return false;
    ++length;
  }
  if (length == kDeviceNameSize) return false;
  for (std::size_t i = length; i < kDeviceNameSize; ++i) {
    if (name[i] != '\0') return false;
  }
  return true;
}

}  // namespace

// Hello: 4 bytes.
std::size_t EncodePayload(const Hello& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U32(m.client_nonce);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, Hello* m) {
  Reader r(data, size);
  m->client_nonce = r.U32();
  return r.Done();
}

// HelloReply: 90 bytes.
std::size_t EncodePayload(const HelloReply& m, std::uint8_t* out, std::size_t capacity) {
  if (!ValidDeviceName(m.device_name)) return 0;
  Writer w(out, capacity);
  w.U32(m.session_id);
  w.U32(m.client_nonce);
  w.U32(m.capabilities);
  const DeviceLimits& l = m.limits;
  w.F64(l.torque_limit);
  w.F64(l.workspace_x_min);
  w.F64(l.workspace_x_max);
  w.F64(l.workspace_y_min);
  w.F64(l.workspace_y_max);
  w.F64(l.max_episode_duration);
  w.U16(l.watchdog_ms);
  w.U16(l.control_rate_hz);
  w.U16(l.samples_per_telemetry_frame);
  w.Bytes(m.device_name, kDeviceNameSize);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, HelloReply* m) {
  Reader r(data, size);
  m->session_id = r.U32();
  m->client_nonce = r.U32();
  m->capabilities = r.U32();
  DeviceLimits& l = m->limits;
  l.torque_limit = r.F64();
  l.workspace_x_min = r.F64();
  l.workspace_x_max = r.F64();
  l.workspace_y_min = r.F64();
  l.workspace_y_max = r.F64();
  l.max_episode_duration = r.F64();
  l.watchdog_ms = r.U16();
  l.control_rate_hz = r.U16();
  l.samples_per_telemetry_frame = r.U16();
  r.Bytes(m->device_name, kDeviceNameSize);
  if (m->session_id == 0 || !ValidDeviceName(m->device_name)) r.Fail();
  return r.Done();
}

// Heartbeat: 20 bytes.
std::size_t EncodePayload(const Heartbeat& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U64(m.sender_time_us);
  w.U64(m.echo_time_us);
  w.U8(static_cast<std::uint8_t>(m.state));
  w.U8(static_cast<std::uint8_t>(m.fault));
  w.U16(m.flags);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, Heartbeat* m) {
  Reader r(data, size);
  m->sender_time_us = r.U64();
  m->echo_time_us = r.U64();
  m->state = ReadState(r);
  m->fault = ReadCause(r);
  m->flags = r.U16();
  return r.Done();
}

// SetGains: 41 bytes.
std::size_t EncodePayload(const SetGains& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U8(static_cast<std::uint8_t>(m.law));
  w.F64(m.kp_x);
  w.F64(m.kp_y);
  w.F64(m.kd_x);
  w.F64(m.kd_y);
  w.F64(m.noise_sd);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, SetGains* m) {
  Reader r(data, size);
  m->law = r.Enum<ControlLaw>(0, 1);
  m->kp_x = r.F64();
  m->kp_y = r.F64();
  m->kd_x = r.F64();
  m->kd_y = r.F64();
  m->noise_sd = r.F64();
  return r.Done();
}

// StartEpisode: 64 bytes.
std::size_t EncodePayload(const StartEpisode& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U32(m.episode_id);
  w.U32(m.ticks);
  w.U64(m.noise_seed);
  const ReferenceParameters& ref = m.reference;
  w.F64(ref.center_x);
  w.F64(ref.center_y);
  w.F64(ref.radius);
  w.F64(ref.period);
  w.F64(ref.ramp_time);
  w.F64(ref.phase);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, StartEpisode* m) {
  Reader r(data, size);
  m->episode_id = r.U32();
  m->ticks = r.U32();
  m->noise_seed = r.U64();
  ReferenceParameters& ref = m->reference;
  ref.center_x = r.F64();
  ref.center_y = r.F64();
  ref.radius = r.F64();
  ref.period = r.F64();
  ref.ramp_time = r.F64();
  ref.phase = r.F64();
  return r.Done();
}

// StopEpisode: 4 bytes.
std::size_t EncodePayload(const StopEpisode& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U32(m.episode_id);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, StopEpisode* m) {
  Reader r(data, size);
  m->episode_id = r.U32();
  return r.Done();
}

// ResendTelemetry: 10 bytes.
std::size_t EncodePayload(const ResendTelemetry& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U32(m.episode_id);
  w.U32(m.first_tick);
  w.U16(m.count);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, ResendTelemetry* m) {
  Reader r(data, size);
  m->episode_id = r.U32();
  m->first_tick = r.U32();
  m->count = r.U16();
  return r.Done();
}

// Telemetry: an 18-byte head, then `count` samples of 50 bytes.
std::size_t EncodePayload(const Telemetry& m, std::uint8_t* out, std::size_t capacity) {
  if (m.count < 1 || m.count > kMaxSamplesPerTelemetry) return 0;
  Writer w(out, capacity);
  w.U64(m.device_time_us);
  w.U32(m.episode_id);
  w.U32(m.first_tick);
  w.U8(static_cast<std::uint8_t>(m.state));
  w.U8(m.count);
  for (int i = 0; i < m.count; ++i) {
    const TelemetrySample& s = m.samples[i];
    for (float v : {s.q1, s.q2, s.q1_dot, s.q2_dot, s.x, s.y, s.a_x, s.a_y, s.tau_cmd1,
                    s.tau_cmd2, s.tau1, s.tau2}) {
      w.F32(v);
    }
    w.U16(s.flags);
  }
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, Telemetry* m) {
  Reader r(data, size);
  m->device_time_us = r.U64();
  m->episode_id = r.U32();
  m->first_tick = r.U32();
  m->state = ReadState(r);
  m->count = r.U8();
  if (m->count < 1 || m->count > kMaxSamplesPerTelemetry) return false;
  for (int i = 0; i < m->count; ++i) {
    TelemetrySample& s = m->samples[i];
    for (float* v : {&s.q1, &s.q2, &s.q1_dot, &s.q2_dot, &s.x, &s.y, &s.a_x, &s.a_y,
                     &s.tau_cmd1, &s.tau_cmd2, &s.tau1, &s.tau2}) {
      *v = r.F32();
    }
    s.flags = r.U16();
  }
  for (int i = m->count; i < kMaxSamplesPerTelemetry; ++i) m->samples[i] = TelemetrySample();
  return r.Done();
}

// EpisodeEnd: 10 bytes.
std::size_t EncodePayload(const EpisodeEnd& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U32(m.episode_id);
  w.U8(static_cast<std::uint8_t>(m.result));
  w.U8(static_cast<std::uint8_t>(m.cause));
  w.U32(m.ticks_run);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, EpisodeEnd* m) {
  Reader r(data, size);
  m->episode_id = r.U32();
  m->result = r.Enum<EpisodeResult>(0, 3);
  m->cause = ReadCause(r);
  m->ticks_run = r.U32();
  return r.Done();
}

// Status: 32 bytes.
std::size_t EncodePayload(const Status& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U8(static_cast<std::uint8_t>(m.state));
  w.U8(static_cast<std::uint8_t>(m.fault));
  w.U16(m.flags);
  w.U32(m.episode_id);
  w.U32(m.frames_received);
  w.U32(m.crc_errors);
  w.U32(m.dropped_frames);
  w.U32(m.watchdog_trips);
  w.F32(m.q1);
  w.F32(m.q2);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, Status* m) {
  Reader r(data, size);
  m->state = ReadState(r);
  m->fault = ReadCause(r);
  m->flags = r.U16();
  m->episode_id = r.U32();
  m->frames_received = r.U32();
  m->crc_errors = r.U32();
  m->dropped_frames = r.U32();
  m->watchdog_trips = r.U32();
  m->q1 = r.F32();
  m->q2 = r.F32();
  return r.Done();
}

// Ack: 9 bytes.
std::size_t EncodePayload(const Ack& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U32(m.acked_sequence);
  w.U8(static_cast<std::uint8_t>(m.acked_type));
  w.U8(static_cast<std::uint8_t>(m.result));
  w.U8(static_cast<std::uint8_t>(m.state));
  w.U16(m.flags);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, Ack* m) {
  Reader r(data, size);
  m->acked_sequence = r.U32();
  const std::uint8_t type = r.U8();
  if (!IsKnownMessageType(type)) r.Fail();
  m->acked_type = static_cast<MessageType>(type);
  m->result = r.Enum<AckResult>(0, 3);
  m->state = ReadState(r);
  m->flags = r.U16();
  return r.Done();
}

// Error: 5 bytes.
std::size_t EncodePayload(const Error& m, std::uint8_t* out, std::size_t capacity) {
  Writer w(out, capacity);
  w.U8(static_cast<std::uint8_t>(m.code));
  w.U32(m.related_sequence);
  return w.Finish();
}
bool DecodePayload(const std::uint8_t* data, std::size_t size, Error* m) {
  Reader r(data, size);
  m->code = r.Enum<ErrorCode>(1, 4);
  m->related_sequence = r.U32();
  return r.Done();
}

bool HasEmptyPayload(MessageType type) {
  switch (type) {
    case MessageType::kEmergencyStop:
    case MessageType::kClearFault:
    case MessageType::kEnable:
    case MessageType::kDisable:
    case MessageType::kHome:
    case MessageType::kStatusRequest:
      return true;
    default:
      return false;
  }
}

std::size_t EncodeEmptyMessage(MessageType type, std::uint32_t session_id,
                               std::uint32_t sequence, std::uint8_t* out, std::size_t capacity) {
  if (!HasEmptyPayload(type)) return 0;
  FrameHeader header;
  header.type = type;
  header.payload_size = 0;
  header.session_id = session_id;
  header.sequence = sequence;
  return EncodeFrame(header, nullptr, 0, out, capacity);
}

bool IsWellFormed(const Frame& frame) {
  const std::uint8_t* p = frame.payload;
  const std::size_t n = frame.header.payload_size;
  if (HasEmptyPayload(frame.header.type)) return n == 0;
  switch (frame.header.type) {
#define BPS_LINK_CASE(T)         \
  case MessageTraits<T>::kType: { \
    T message;                   \
    return DecodePayload(p, n, &message); \
  }
    BPS_LINK_CASE(Hello)
    BPS_LINK_CASE(HelloReply)
    BPS_LINK_CASE(Heartbeat)
    BPS_LINK_CASE(SetGains)
    BPS_LINK_CASE(StartEpisode)
    BPS_LINK_CASE(StopEpisode)
    BPS_LINK_CASE(ResendTelemetry)
    BPS_LINK_CASE(Telemetry)
    BPS_LINK_CASE(EpisodeEnd)
    BPS_LINK_CASE(Status)
    BPS_LINK_CASE(Ack)
    BPS_LINK_CASE(Error)
#undef BPS_LINK_CASE
    default:
      return false;
  }
}

}  // namespace bps::link
