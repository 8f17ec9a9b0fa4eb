// The payload codec: every message type survives encode -> frame -> decoder -> decode with
// non-default values in every field; payloads have exactly PROTOCOL.md's sizes; decoding
// refuses every other size, out-of-range enums, non-finite numbers and bad device names; the
// example frame printed in PROTOCOL.md is what the encoder produces.

#include <QTest>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "link/protocol/frame.h"
#include "link/protocol/payload_codec.h"

namespace bps::link {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <typename T>
Bytes Payload(const T& message) {
  Bytes out(kMaxPayload);
  out.resize(EncodePayload(message, out.data(), out.size()));
  return out;
}

// Encodes `message` as a frame, decodes it with the stream decoder and the payload codec,
// and re-encodes the result: the payload bytes must be equal. Every test value differs from
// its field's default, so a field the decoder forgot would change the bytes.
template <typename T>
bool RoundTrip(const T& message, T* decoded) {
  std::uint8_t frame_bytes[kMaxFrameSize];
  const std::size_t size = EncodeMessage(message, 0xC0FFEEu, 42, frame_bytes, sizeof frame_bytes);
  if (size == 0) return false;
  StreamDecoder decoder;
  decoder.Feed(frame_bytes, size);
  Frame frame;
  if (!decoder.Next(&frame)) return false;
  if (frame.header.type != MessageTraits<T>::kType || frame.header.session_id != 0xC0FFEEu ||
      frame.header.sequence != 42u || !IsWellFormed(frame)) {
    return false;
  }
  if (!DecodeMessage(frame, decoded)) return false;
  return Payload(*decoded) == Payload(message);
}

// Every size but the right one is refused.
template <typename T>
bool RefusesOtherSizes(const T& message) {
  Bytes bytes = Payload(message);
  const std::size_t right = bytes.size();
  bytes.resize(kMaxPayload, 0);
  for (std::size_t size = 0; size <= kMaxPayload; ++size) {
    T decoded;
    if (size != right && DecodePayload(bytes.data(), size, &decoded)) return false;
  }
  return true;
}

// The payload with byte `offset` set to `value` is refused.
template <typename T>
bool RefusesByte(const T& message, std::size_t offset, std::uint8_t value) {
  Bytes bytes = Payload(message);
  bytes.at(offset) = value;
  T decoded;
  return !DecodePayload(bytes.data(), bytes.size(), &decoded);
}

template <typename T>
bool RefusesDouble(const T& message, std::size_t offset, double value) {
  Bytes bytes = Payload(message);
  std::uint64_t bits;
  std::memcpy(&bits, &value, 8);
  for (int i = 0; i < 8; ++i) bytes.at(offset + i) = static_cast<std::uint8_t>(bits >> (8 * i));
  T decoded;
  return !DecodePayload(bytes.data(), bytes.size(), &decoded);
}

HelloReply TestHelloReply() {
  HelloReply m;
  m.session_id = 0x5E551011u;
  m.client_nonce = 0xABCDEF01u;
  m.capabilities = kCapPlainPd | kCapComputedTorque | kCapHoming | kCapTelemetryResend;
  m.limits.torque_limit = 0.75;
  m.limits.workspace_x_min = -0.1;
  m.limits.workspace_x_max = 0.09;
  m.limits.workspace_y_min = 0.12;
  m.limits.workspace_y_max = 0.3;
  m.limits.max_episode_duration = 6.5;
  m.limits.watchdog_ms = 150;
  m.limits.control_rate_hz = 2000;
  m.limits.samples_per_telemetry_frame = 12;
  std::strcpy(m.device_name, "bps-pantograph-emulator");
  return m;
}

Telemetry TestTelemetry(int count) {
  Telemetry m;
  m.device_time_us = 123456789012ull;
  m.episode_id = 77;
  m.first_tick = 4091;
  m.state = DeviceState::kRunning;
  m.count = static_cast<std::uint8_t>(count);
  for (int i = 0; i < count; ++i) {
    TelemetrySample& s = m.samples[i];
    const float f = static_cast<float>(i + 1);
    s.q1 = 0.1f * f; s.q2 = 2.9f - 0.01f * f;
    s.q1_dot = -0.5f * f; s.q2_dot = 0.25f * f;
    s.x = 0.001f * f; s.y = 0.22f + 0.0001f * f;
    s.a_x = -1.5f * f; s.a_y = 3.25f;
    s.tau_cmd1 = 1.2f; s.tau_cmd2 = -1.3f * f;
    s.tau1 = 1.0f; s.tau2 = -1.0f;
    s.flags = static_cast<std::uint16_t>(kFlagMotorsEnabled | kFlagGainsSet | i);
  }
  return m;
}

SetGains TestGains() {
  SetGains m;
  m.law = ControlLaw::kComputedTorque;
  m.kp_x = 400.5;
  m.kp_y = 380.25;
  m.kd_x = 20.125;
  m.kd_y = 19.0625;
  m.noise_sd = 0.75;
  return m;
}

std::string Hex(const std::uint8_t* data, std::size_t size) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < size; ++i) {
    if (i > 0) out += ' ';
    out += digits[data[i] >> 4];
    out += digits[data[i] & 15];
  }
  return out;
}

}  // namespace

class PayloadCodecTest : public QObject {
  Q_OBJECT

 private slots:
  void sizesAreTheDocumentedLayouts() {
    QCOMPARE(Payload(Hello{}).size(), std::size_t{4});
    QCOMPARE(Payload(TestHelloReply()).size(), std::size_t{90});
    QCOMPARE(Payload(Heartbeat{}).size(), std::size_t{20});
    QCOMPARE(Payload(SetGains{}).size(), std::size_t{41});
    QCOMPARE(Payload(StartEpisode{}).size(), std::size_t{64});
    QCOMPARE(Payload(StopEpisode{}).size(), std::size_t{4});
    QCOMPARE(Payload(ResendTelemetry{}).size(), std::size_t{10});
    QCOMPARE(Payload(TestTelemetry(1)).size(), std::size_t{18 + 50});
    QCOMPARE(Payload(TestTelemetry(10)).size(), std::size_t{18 + 500});
    QCOMPARE(Payload(TestTelemetry(kMaxSamplesPerTelemetry)).size(),
             std::size_t{18 + 50 * kMaxSamplesPerTelemetry});
    QCOMPARE(Payload(EpisodeEnd{}).size(), std::size_t{10});
    QCOMPARE(Payload(Status{}).size(), std::size_t{32});
    QCOMPARE(Payload(Ack{}).size(), std::size_t{9});
    QCOMPARE(Payload(Error{}).size(), std::size_t{5});
    // Too small an output buffer: 0, never a partial payload.
    std::uint8_t small[40];
    QCOMPARE(EncodePayload(TestGains(), small, sizeof small), std::size_t{0});
  }

  void roundTripOfEveryMessage() {
    {
      Hello m, d;
      m.client_nonce = 0xDEADBEEFu;
      QVERIFY(RoundTrip(m, &d));
      QCOMPARE(d.client_nonce, 0xDEADBEEFu);
    }
    {
      HelloReply d;
      QVERIFY(RoundTrip(TestHelloReply(), &d));
      QCOMPARE(d.limits.watchdog_ms, std::uint16_t{150});
      QCOMPARE(std::string(d.device_name), std::string("bps-pantograph-emulator"));
    }
    {
      Heartbeat m, d;
      m.sender_time_us = 0x0102030405060708ull;
      m.echo_time_us = 0x1112131415161718ull;
      m.state = DeviceState::kEStopped;
      m.fault = FaultCause::kEmergencyStop;
      m.flags = kFlagTorqueZero | kFlagSessionActive;
      QVERIFY(RoundTrip(m, &d));
      QCOMPARE(d.state, DeviceState::kEStopped);
    }
    {
      SetGains d;
      QVERIFY(RoundTrip(TestGains(), &d));
      QCOMPARE(d.kd_y, 19.0625);
      QCOMPARE(d.law, ControlLaw::kComputedTorque);
    }
    {
      StartEpisode m, d;
      m.episode_id = 9;
      m.ticks = 4321;
      m.noise_seed = 0xFEDCBA9876543210ull;
      m.reference = {0.01, 0.2, 0.03, 2.0, 0.25, -1.5};
      QVERIFY(RoundTrip(m, &d));
      QCOMPARE(d.noise_seed, 0xFEDCBA9876543210ull);
      QCOMPARE(d.reference.phase, -1.5);
    }
    {
      StopEpisode m, d;
      m.episode_id = 1234567;
      QVERIFY(RoundTrip(m, &d));
    }
    {
      ResendTelemetry m, d;
      m.episode_id = 3;
      m.first_tick = 4990;
      m.count = 11;
      QVERIFY(RoundTrip(m, &d));
      QCOMPARE(d.first_tick, 4990u);
    }
    for (int count : {1, 10, kMaxSamplesPerTelemetry}) {
      Telemetry d;
      QVERIFY(RoundTrip(TestTelemetry(count), &d));
      QCOMPARE(int{d.count}, count);
      QCOMPARE(d.samples[count - 1].q2_dot, 0.25f * static_cast<float>(count));
    }
    {
      EpisodeEnd m, d;
      m.episode_id = 5;
      m.result = EpisodeResult::kAborted;
      m.cause = FaultCause::kWatchdog;
      m.ticks_run = 2711;
      QVERIFY(RoundTrip(m, &d));
      QCOMPARE(d.cause, FaultCause::kWatchdog);
    }
    {
      Status m, d;
      m.state = DeviceState::kFaulted;
      m.fault = FaultCause::kWorkspace;
      m.flags = kFlagHomed;
      m.episode_id = 8;
      m.frames_received = 100000;
      m.crc_errors = 3;
      m.dropped_frames = 17;
      m.watchdog_trips = 2;
      m.q1 = 0.3f;
      m.q2 = 2.8f;
      QVERIFY(RoundTrip(m, &d));
      QCOMPARE(d.q2, 2.8f);
    }
    {
      Ack m, d;
      m.acked_sequence = 999;
      m.acked_type = MessageType::kEmergencyStop;
      m.result = AckResult::kWrongState;
      m.state = DeviceState::kEStopped;
      m.flags = kFlagTorqueZero;
      QVERIFY(RoundTrip(m, &d));
      QCOMPARE(d.acked_type, MessageType::kEmergencyStop);
    }
    {
      Error m, d;
      m.code = ErrorCode::kBusy;
      m.related_sequence = 31;
      QVERIFY(RoundTrip(m, &d));
      QCOMPARE(d.code, ErrorCode::kBusy);
    }
  }

  void emptyMessages() {
    for (MessageType type : {MessageType::kEmergencyStop, MessageType::kClearFault,
                             MessageType::kEnable, MessageType::kDisable, MessageType::kHome,
                             MessageType::kStatusRequest}) {
      std::uint8_t out[kMaxFrameSize];
      const std::size_t size = EncodeEmptyMessage(type, 7, 8, out, sizeof out);
      QCOMPARE(size, kHeaderSize + kCrcSize);
      StreamDecoder d;
      d.Feed(out, size);
      Frame frame;
      QVERIFY(d.Next(&frame));
      QCOMPARE(frame.header.type, type);
      QVERIFY(IsWellFormed(frame));
      // An empty type with a payload is not well formed.
      FrameHeader header;
      header.type = type;
      const std::uint8_t one = 0;
      const std::size_t n = EncodeFrame(header, &one, 1, out, sizeof out);
      d.Feed(out, n);
      QVERIFY(d.Next(&frame));
      QVERIFY(!IsWellFormed(frame));
    }
    std::uint8_t out[kMaxFrameSize];
    QCOMPARE(EncodeEmptyMessage(MessageType::kSetGains, 7, 8, out, sizeof out), std::size_t{0});
  }

  void refusesWrongSizes() {
    QVERIFY(RefusesOtherSizes(Hello{}));
    QVERIFY(RefusesOtherSizes(TestHelloReply()));
    QVERIFY(RefusesOtherSizes(Heartbeat{}));
    QVERIFY(RefusesOtherSizes(TestGains()));
    QVERIFY(RefusesOtherSizes(StartEpisode{}));
    QVERIFY(RefusesOtherSizes(StopEpisode{}));
    QVERIFY(RefusesOtherSizes(ResendTelemetry{}));
    QVERIFY(RefusesOtherSizes(TestTelemetry(1)));
    QVERIFY(RefusesOtherSizes(TestTelemetry(7)));
    QVERIFY(RefusesOtherSizes(EpisodeEnd{}));
    QVERIFY(RefusesOtherSizes(Status{}));
    QVERIFY(RefusesOtherSizes(Ack{}));
    QVERIFY(RefusesOtherSizes(Error{}));
    // A telemetry count that disagrees with the size, or out of 1..16.
    for (std::uint8_t count : {0, 2, 4, kMaxSamplesPerTelemetry + 1, 255}) {
      QVERIFY(RefusesByte(TestTelemetry(3), 17, count));
    }
    Telemetry none = TestTelemetry(1);
    none.count = 0;
    QCOMPARE(Payload(none).size(), std::size_t{0});
    none.count = kMaxSamplesPerTelemetry + 1;
    QCOMPARE(Payload(none).size(), std::size_t{0});
  }

  void refusesOutOfRangeEnums() {
    // One past the last value and 0xFF for each enum field (offsets from PROTOCOL.md).
    QVERIFY(RefusesByte(Heartbeat{}, 16, 6));     // state
    QVERIFY(RefusesByte(Heartbeat{}, 17, 8));     // fault
    QVERIFY(RefusesByte(Heartbeat{}, 16, 0xFF));
    QVERIFY(RefusesByte(TestGains(), 0, 2));      // law
    QVERIFY(RefusesByte(TestTelemetry(1), 16, 6));  // state
    QVERIFY(RefusesByte(EpisodeEnd{}, 4, 4));     // result
    QVERIFY(RefusesByte(EpisodeEnd{}, 5, 8));     // cause
    QVERIFY(RefusesByte(Status{}, 0, 6));
    QVERIFY(RefusesByte(Status{}, 1, 0xFF));
    QVERIFY(RefusesByte(Ack{}, 4, 0x7F));         // acked type: not a message type
    QVERIFY(RefusesByte(Ack{}, 4, 0x00));
    QVERIFY(RefusesByte(Ack{}, 5, 4));            // result
    QVERIFY(RefusesByte(Ack{}, 6, 6));            // state
    QVERIFY(RefusesByte(Error{}, 0, 0));          // code: 1..4
    QVERIFY(RefusesByte(Error{}, 0, 5));
    // The last valid values are accepted (the bounds are not off by one).
    QVERIFY(!RefusesByte(Heartbeat{}, 16, 5));
    QVERIFY(!RefusesByte(Heartbeat{}, 17, 7));
    QVERIFY(!RefusesByte(TestGains(), 0, 1));
    QVERIFY(!RefusesByte(EpisodeEnd{}, 4, 3));
    QVERIFY(!RefusesByte(Ack{}, 5, 3));
    QVERIFY(!RefusesByte(Error{}, 0, 4));
  }

  void refusesNonFiniteNumbersAndBadNames() {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(RefusesDouble(TestGains(), 1, nan));       // kp_x
    QVERIFY(RefusesDouble(TestGains(), 33, -inf));     // noise_sd
    QVERIFY(RefusesDouble(StartEpisode{}, 16, inf));   // center_x
    QVERIFY(RefusesDouble(TestHelloReply(), 12, nan));  // torque_limit
    QVERIFY(!RefusesDouble(TestGains(), 33, -0.5));    // a range, not a format: the device's
                                                       // Ack{kBadArgument}
    // A NaN float in a telemetry sample (q1 of sample 0 at offset 18).
    Bytes t = Payload(TestTelemetry(2));
    t[18] = 0x00; t[19] = 0x00; t[20] = 0xC0; t[21] = 0x7F;
    Telemetry decoded;
    QVERIFY(!DecodePayload(t.data(), t.size(), &decoded));
    // HelloReply: session 0, an unterminated or non-ASCII name.
    HelloReply reply = TestHelloReply();
    Bytes zero_session = Payload(reply);
    std::memset(zero_session.data(), 0, 4);
    HelloReply r;
    QVERIFY(!DecodePayload(zero_session.data(), zero_session.size(), &r));
    QVERIFY(RefusesByte(reply, 66 + 23, 'x'));   // the terminating NUL
    QVERIFY(RefusesByte(reply, 66, 0x07));       // a control character
    QVERIFY(RefusesByte(reply, 66 + 5, 0x00));   // a NUL, then name bytes again
    HelloReply short_name = TestHelloReply(), decoded_reply;
    std::memset(short_name.device_name, 0, sizeof short_name.device_name);
    std::strcpy(short_name.device_name, "emu");    // a shorter name is fine
    QVERIFY(RoundTrip(short_name, &decoded_reply));
    QCOMPARE(std::string(decoded_reply.device_name), std::string("emu"));
    std::memset(reply.device_name, 'x', sizeof reply.device_name);
    QCOMPARE(Payload(reply).size(), std::size_t{0});  // the encoder refuses it too
  }

  // The example frame printed in PROTOCOL.md ("Example frame"): SetGains in session
  // 0x11223344, sequence 5.
  void exampleFrameOfTheDocument() {
    std::uint8_t out[kMaxFrameSize];
    const std::size_t size = EncodeMessage(TestGains(), 0x11223344u, 5, out, sizeof out);
    QCOMPARE(size, std::size_t{59});
    const std::string hex = Hex(out, size);
    qInfo("example frame: %s", hex.c_str());
    qInfo("crc: %08x", FrameCrc(out + 2, size - 6));
    QCOMPARE(hex, std::string(
        "a5 5a 01 10 29 00 44 33 22 11 05 00 00 00 01 00 00 00 00 00 08 79 40 00 00 00 00 "
        "00 c4 77 40 00 00 00 00 00 20 34 40 00 00 00 00 00 10 33 40 00 00 00 00 00 00 e8 "
        "3f 2e fb 57 05"));
  }
};

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::PayloadCodecTest)
#include "payload_codec_test.moc"
