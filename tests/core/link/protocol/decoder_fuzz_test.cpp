// Fuzzing the receive path with a fixed seed: 120,000 frames (valid messages of every type
// with random field values, mutations of them, and random frames, some with a correct CRC over
// random contents) fed as a serial stream in random splits and as UDP datagrams. Checked
// after every step:
//   - every frame the decoder returns carries a correct CRC over its own bytes, version 1, a
//     known type and a length <= kMaxPayload;
//   - every frame returned either decodes as its type, and then re-encodes to the same payload
//     bytes (the codec is canonical: nothing is read that is not written), or is refused by
//     IsWellFormed; decoding it as any other type is refused;
//   - every intact frame fed is returned, in order (resynchronisation loses nothing valid);
//   - bytes fed == bytes in returned frames + bytes dropped + bytes still buffered, and the
//     frame counter is the number of frames returned.
// The payload decoders are also fed random payloads of every size directly.

#include <QTest>

#include <cstdint>
#include <cstring>
#include <algorithm>
#include <random>
#include <vector>

#include "link/protocol/frame.h"
#include "link/protocol/payload_codec.h"

namespace bps::link {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Rng = std::mt19937_64;

constexpr int kFrames = 120000;

std::uint64_t U64(Rng& rng) { return rng(); }
std::uint32_t U32(Rng& rng) { return static_cast<std::uint32_t>(rng()); }
std::uint16_t U16(Rng& rng) { return static_cast<std::uint16_t>(rng()); }
std::uint8_t U8(Rng& rng) { return static_cast<std::uint8_t>(rng()); }
int Int(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
double Real(Rng& rng) { return std::uniform_real_distribution<double>(-1e3, 1e3)(rng); }
float Float(Rng& rng) { return static_cast<float>(Real(rng)); }

template <typename T>
Bytes Frame(const T& m, std::uint32_t sequence) {
  Bytes out(kMaxFrameSize);
  out.resize(EncodeMessage(m, 0xA5A55A5Au, sequence, out.data(), out.size()));
  return out;
}

// A valid message of a random type with random field values (enums in range).
Bytes RandomMessage(Rng& rng, std::uint32_t sequence) {
  switch (Int(rng, 0, 18)) {
    case 0: { Hello m; m.client_nonce = U32(rng); return Frame(m, sequence); }
    case 1: {
      HelloReply m;
      m.session_id = U32(rng) | 1u;
      m.client_nonce = U32(rng);
      m.capabilities = U32(rng);
      m.limits = {Real(rng), Real(rng), Real(rng), Real(rng), Real(rng), Real(rng),
                  U16(rng), U16(rng), U16(rng)};
      const int n = Int(rng, 0, 23);
      for (int i = 0; i < n; ++i) m.device_name[i] = static_cast<char>(Int(rng, 0x20, 0x7E));
      return Frame(m, sequence);
    }
    case 2: {
      Heartbeat m{U64(rng), U64(rng), static_cast<DeviceState>(Int(rng, 0, 5)),
                  static_cast<FaultCause>(Int(rng, 0, 7)), U16(rng)};
      return Frame(m, sequence);
    }
    case 3: {
      SetGains m{static_cast<ControlLaw>(Int(rng, 0, 1)), Real(rng), Real(rng), Real(rng),
                 Real(rng), Real(rng)};
      return Frame(m, sequence);
    }
    case 4: {
      StartEpisode m{U32(rng), U32(rng), U64(rng),
                     {Real(rng), Real(rng), Real(rng), Real(rng), Real(rng), Real(rng)}};
      return Frame(m, sequence);
    }
    case 5: { StopEpisode m{U32(rng)}; return Frame(m, sequence); }
    case 6: { ResendTelemetry m{U32(rng), U32(rng), U16(rng)}; return Frame(m, sequence); }
    case 7: case 8: case 9: {  // telemetry is most of the traffic
      Telemetry m;
      m.device_time_us = U64(rng);
      m.episode_id = U32(rng);
      m.first_tick = U32(rng);
      m.state = static_cast<DeviceState>(Int(rng, 0, 5));
      m.count = static_cast<std::uint8_t>(Int(rng, 1, kMaxSamplesPerTelemetry));
      for (int i = 0; i < m.count; ++i) {
        m.samples[i] = {Float(rng), Float(rng), Float(rng), Float(rng), Float(rng), Float(rng),
                        Float(rng), Float(rng), Float(rng), Float(rng), Float(rng), Float(rng),
                        U16(rng)};
      }
      return Frame(m, sequence);
    }
    case 10: {
      EpisodeEnd m{U32(rng), static_cast<EpisodeResult>(Int(rng, 0, 3)),
                   static_cast<FaultCause>(Int(rng, 0, 7)), U32(rng)};
      return Frame(m, sequence);
    }
    case 11: {
      Status m{static_cast<DeviceState>(Int(rng, 0, 5)), static_cast<FaultCause>(Int(rng, 0, 7)),
               U16(rng), U32(rng), U32(rng), U32(rng), U32(rng), U32(rng), Float(rng),
               Float(rng)};
      return Frame(m, sequence);
    }
    case 12: {
      Ack m{U32(rng), MessageType::kEmergencyStop, static_cast<AckResult>(Int(rng, 0, 3)),
            static_cast<DeviceState>(Int(rng, 0, 5)), U16(rng)};
      return Frame(m, sequence);
    }
    case 13: {
      Error m{static_cast<ErrorCode>(Int(rng, 1, 4)), U32(rng)};
      return Frame(m, sequence);
    }
    default: {
      const MessageType empty[] = {MessageType::kEmergencyStop, MessageType::kClearFault,
                                   MessageType::kEnable, MessageType::kDisable,
                                   MessageType::kHome};
      Bytes out(kMaxFrameSize);
      out.resize(EncodeEmptyMessage(empty[Int(rng, 0, 4)], 1, sequence, out.data(), out.size()));
      return out;
    }
  }
}

// A frame with a correct CRC over random contents: random type byte (known or not), random
// payload of a random size, sometimes the right size for its type.
Bytes RandomValidFrame(Rng& rng, std::uint32_t sequence) {
  FrameHeader header;
  header.type = static_cast<MessageType>(Int(rng, 0, 3) == 0 ? U8(rng) : Int(rng, 0x01, 0x24));
  header.sequence = sequence;
  header.session_id = U32(rng);
  const std::size_t sizes[] = {0, 4, 5, 9, 10, 20, 32, 41, 64, 68, 90, 518, 818};
  const std::size_t n = Int(rng, 0, 1) ? sizes[Int(rng, 0, 12)] : Int(rng, 0, 1024);
  Bytes payload(n);
  for (auto& b : payload) b = U8(rng);
  Bytes out(kMaxFrameSize);
  out.resize(EncodeFrame(header, payload.data(), n, out.data(), out.size()));
  return out;
}

// Random bytes, sometimes starting with a start marker and a plausible header.
Bytes RandomBytes(Rng& rng) {
  Bytes out(static_cast<std::size_t>(Int(rng, 1, 1100)));
  for (auto& b : out) b = U8(rng);
  if (Int(rng, 0, 1) && out.size() >= 6) {
    out[0] = kStartMarker0;
    out[1] = kStartMarker1;
    out[2] = Int(rng, 0, 3) ? kProtocolVersion : U8(rng);
    out[3] = static_cast<std::uint8_t>(Int(rng, 0x01, 0x24));
    const std::uint16_t length = static_cast<std::uint16_t>(Int(rng, 0, 1100));
    out[4] = static_cast<std::uint8_t>(length);
    out[5] = static_cast<std::uint8_t>(length >> 8);
  }
  return out;
}

// One mutation of a valid frame: bit flips, byte overwrites, insertions, deletions, cuts,
// a header field rewritten, or a splice with random bytes.
Bytes Mutate(Rng& rng, Bytes f) {
  const int kind = Int(rng, 0, 6);
  const auto pos = [&](std::size_t size) { return static_cast<std::size_t>(Int(rng, 0, int(size) - 1)); };
  switch (kind) {
    case 0:
      for (int i = Int(rng, 1, 4); i > 0; --i) f[pos(f.size())] ^= static_cast<std::uint8_t>(1u << Int(rng, 0, 7));
      break;
    case 1: f[pos(f.size())] = U8(rng); break;
    case 2: f.insert(f.begin() + static_cast<long>(pos(f.size())), U8(rng)); break;
    case 3: f.erase(f.begin() + static_cast<long>(pos(f.size()))); break;
    case 4: f.resize(pos(f.size())); break;                       // cut short
    case 5: f[Int(rng, 2, 13)] = U8(rng); break;                  // a header byte
    default: {                                                    // splice
      const Bytes junk = RandomBytes(rng);
      const std::size_t at = pos(f.size());
      f.resize(at);
      f.insert(f.end(), junk.begin(), junk.begin() + Int(rng, 0, int(junk.size())));
    }
  }
  return f;
}

// The frame's bytes as returned by the decoder (header, payload and CRC are contiguous).
Bytes BytesOf(const link::Frame& frame) {
  const std::uint8_t* start = frame.payload - kHeaderSize;
  return Bytes(start, start + kHeaderSize + frame.header.payload_size + kCrcSize);
}

template <typename T>
bool CanonicalIfDecodes(const link::Frame& frame, bool* decoded_as_some_type) {
  T m;
  if (!DecodeMessage(frame, &m)) return true;
  *decoded_as_some_type = true;
  Bytes out(kMaxPayload);
  out.resize(EncodePayload(m, out.data(), out.size()));
  return out.size() == frame.header.payload_size &&
         std::memcmp(out.data(), frame.payload, out.size()) == 0;
}

struct Outcome {
  bool ok = true;
  const char* failure = "";
  std::uint64_t returned = 0, well_formed = 0, refused_payloads = 0;
};

// Checks one returned frame; false with a reason on the first violation.
bool CheckFrame(const link::Frame& frame, Outcome* out) {
  const Bytes b = BytesOf(frame);
  const std::size_t n = frame.header.payload_size;
  std::uint32_t stored = 0;
  for (int i = 0; i < 4; ++i) stored |= std::uint32_t{b[kHeaderSize + n + i]} << (8 * i);
  if (b[0] != kStartMarker0 || b[1] != kStartMarker1 || frame.header.version != kProtocolVersion ||
      n > kMaxPayload || !IsKnownMessageType(static_cast<std::uint8_t>(frame.header.type)) ||
      FrameCrc(b.data() + 2, kHeaderSize - 2 + n) != stored) {
    out->failure = "a returned frame without a valid header and CRC";
    return false;
  }
  bool decoded = false;
  const bool canonical =
      CanonicalIfDecodes<Hello>(frame, &decoded) && CanonicalIfDecodes<HelloReply>(frame, &decoded) &&
      CanonicalIfDecodes<Heartbeat>(frame, &decoded) && CanonicalIfDecodes<SetGains>(frame, &decoded) &&
      CanonicalIfDecodes<StartEpisode>(frame, &decoded) &&
      CanonicalIfDecodes<StopEpisode>(frame, &decoded) &&
      CanonicalIfDecodes<ResendTelemetry>(frame, &decoded) &&
      CanonicalIfDecodes<Telemetry>(frame, &decoded) &&
      CanonicalIfDecodes<EpisodeEnd>(frame, &decoded) && CanonicalIfDecodes<Status>(frame, &decoded) &&
      CanonicalIfDecodes<Ack>(frame, &decoded) && CanonicalIfDecodes<Error>(frame, &decoded);
  if (!canonical) {
    out->failure = "a decoded payload that does not re-encode to its bytes";
    return false;
  }
  const bool empty_ok = HasEmptyPayload(frame.header.type) && n == 0;
  if (IsWellFormed(frame) != (decoded || empty_ok)) {
    out->failure = "IsWellFormed disagrees with the typed decoders";
    return false;
  }
  ++(IsWellFormed(frame) ? out->well_formed : out->refused_payloads);
  ++out->returned;
  return true;
}

bool CountersAddUp(const StreamDecoder& d, std::uint64_t returned) {
  const DecoderCounters& c = d.counters();
  return c.bytes == c.frame_bytes + c.dropped_bytes + d.buffered() && c.frames == returned;
}

// The pieces fed: each is an intact frame (expected back, byte for byte) or not.
struct Piece {
  Bytes bytes;
  bool intact = false;
};

std::vector<Piece> MakePieces(Rng& rng) {
  std::vector<Piece> pieces;
  pieces.reserve(kFrames);
  for (int i = 0; i < kFrames; ++i) {
    const auto sequence = static_cast<std::uint32_t>(i + 1);
    const int kind = Int(rng, 0, 9);
    if (kind < 4) pieces.push_back({RandomMessage(rng, sequence), true});
    else if (kind < 8) pieces.push_back({Mutate(rng, RandomMessage(rng, sequence)), false});
    else if (kind < 9) pieces.push_back({RandomValidFrame(rng, sequence), false});
    else pieces.push_back({RandomBytes(rng), false});
  }
  return pieces;
}

}  // namespace

class DecoderFuzzTest : public QObject {
  Q_OBJECT

 private slots:
  void streamInRandomSplits() {
    Rng rng(20261216);
    const std::vector<Piece> pieces = MakePieces(rng);
    Bytes stream;
    struct Intact {
      std::size_t offset, size;
    };
    std::vector<Intact> intact;  // where the intact frames are in the stream
    for (const Piece& p : pieces) {
      if (p.intact) intact.push_back({stream.size(), p.bytes.size()});
      stream.insert(stream.end(), p.bytes.begin(), p.bytes.end());
    }
    StreamDecoder d;
    Outcome out;
    struct Span {
      std::size_t begin, end;
    };
    std::vector<Span> returned;
    std::size_t pos = 0;
    while (pos < stream.size()) {
      // Chunks of 1 .. kMaxFrameSize bytes: the decoder's no-loss contract (frame.h).
      const std::size_t chunk = std::min<std::size_t>(
          stream.size() - pos, Int(rng, 0, 3) == 0 ? 1 : Int(rng, 1, int(kMaxFrameSize)));
      d.Feed(stream.data() + pos, chunk);
      pos += chunk;
      link::Frame frame;
      while (d.Next(&frame)) {
        if (!CheckFrame(frame, &out)) QFAIL(out.failure);
        // Bytes leave the decoder in stream order, so the frame's offset in the stream is
        // everything returned or dropped before it.
        const Bytes bytes = BytesOf(frame);
        const std::size_t end = d.counters().frame_bytes + d.counters().dropped_bytes;
        const std::size_t begin = end - bytes.size();
        QVERIFY2(std::equal(bytes.begin(), bytes.end(), stream.begin() + long(begin)),
                 "a returned frame is not the stream's bytes at its offset");
        returned.push_back({begin, end});
      }
      QVERIFY2(CountersAddUp(d, out.returned), "bytes or frames do not add up");
    }
    // Every intact frame is returned, unless a frame the decoder returned overlaps it: a
    // mutated piece (one cut short, say) and the bytes after it can form a valid frame by
    // chance, which the decoder rightly returns.
    std::size_t found = 0, overlapped = 0, r = 0;
    for (const auto& [offset, size] : intact) {
      while (r < returned.size() && returned[r].end <= offset) ++r;
      if (r < returned.size() && returned[r].begin == offset) {
        ++found;
      } else if (r < returned.size() && returned[r].begin < offset + size) {
        ++overlapped;
      } else {
        QFAIL(qPrintable(QString("the intact frame at stream offset %1 was lost").arg(offset)));
      }
    }
    const DecoderCounters& c = d.counters();
    qInfo("stream: %zu bytes, %llu frames returned (%llu well formed, %llu refused by the "
          "payload codec); %zu intact fed, %zu returned, %zu overlapped by a frame formed by "
          "chance; crc %llu, truncated %llu, oversized %llu, bad version %llu, unknown type "
          "%llu, garbage bytes %llu",
          stream.size(), (unsigned long long)out.returned, (unsigned long long)out.well_formed,
          (unsigned long long)out.refused_payloads, intact.size(), found, overlapped,
          (unsigned long long)c.crc_errors, (unsigned long long)c.truncated,
          (unsigned long long)c.oversized, (unsigned long long)c.bad_version,
          (unsigned long long)c.unknown_type, (unsigned long long)c.garbage_bytes);
    // A chance frame needs a cut that ends where the next piece continues it: rare.
    QVERIFY(overlapped * 1000 < intact.size());
    // Every kind of refusal happened, so each path was exercised.
    QVERIFY(c.crc_errors > 0 && c.truncated > 0 && c.oversized > 0 && c.bad_version > 0 &&
            c.unknown_type > 0 && out.refused_payloads > 0);
  }

  void datagrams() {
    Rng rng(15);
    const std::vector<Piece> pieces = MakePieces(rng);
    StreamDecoder d;
    Outcome out;
    std::uint64_t intact_returned = 0, intact_fed = 0;
    for (const Piece& p : pieces) {
      d.Feed(p.bytes.data(), p.bytes.size());
      link::Frame frame;
      std::uint64_t got = 0;
      bool intact_seen = false;
      while (d.Next(&frame)) {
        if (!CheckFrame(frame, &out)) QFAIL(out.failure);
        ++got;
        if (p.intact && BytesOf(frame) == p.bytes) intact_seen = true;
      }
      d.EndOfDatagram();
      QCOMPARE(d.buffered(), std::size_t{0});  // nothing crosses a datagram boundary
      QVERIFY2(CountersAddUp(d, out.returned), "bytes or frames do not add up");
      if (p.intact) {
        ++intact_fed;
        QVERIFY(intact_seen);
        QCOMPARE(got, std::uint64_t{1});
        ++intact_returned;
      }
    }
    qInfo("datagrams: %llu frames returned, %llu intact of %llu; truncated %llu",
          (unsigned long long)out.returned, (unsigned long long)intact_returned,
          (unsigned long long)intact_fed, (unsigned long long)d.counters().truncated);
    QVERIFY(d.counters().truncated > 0);
  }

  // Frames with a correct CRC, a known type and a random payload, at the sizes the layouts
  // have half of the time (so that the field checks, not only the size check, are reached).
  void randomPayloadsOfKnownTypes() {
    Rng rng(7);
    const std::size_t sizes[] = {0, 4, 5, 9, 10, 20, 32, 41, 64, 68, 90, 518, 818};
    StreamDecoder d;
    Outcome out;
    for (int trial = 0; trial < 20000; ++trial) {
      FrameHeader header;
      do {
        header.type = static_cast<MessageType>(Int(rng, 0x01, 0x24));
      } while (!IsKnownMessageType(static_cast<std::uint8_t>(header.type)));
      header.sequence = static_cast<std::uint32_t>(trial + 1);
      const std::size_t n = Int(rng, 0, 1) ? sizes[Int(rng, 0, 12)] : Int(rng, 0, int(kMaxPayload));
      Bytes payload(n);
      for (auto& b : payload) b = U8(rng);
      // Telemetry: make the count agree with the size some of the time.
      if (n >= 68 && (n - 18) % 50 == 0 && Int(rng, 0, 1)) payload[17] = std::uint8_t((n - 18) / 50);
      // Enum bytes in range some of the time: the first byte is an enum in several layouts.
      if (n > 0 && Int(rng, 0, 1)) payload[0] = U8(rng) % 4;
      Bytes f(kMaxFrameSize);
      f.resize(EncodeFrame(header, payload.data(), n, f.data(), f.size()));
      d.Feed(f.data(), f.size());
      link::Frame frame;
      QVERIFY(d.Next(&frame));
      if (!CheckFrame(frame, &out)) QFAIL(out.failure);
      QVERIFY(!d.Next(&frame));
    }
    qInfo("random payloads: %llu of 20000 well formed (and canonical), %llu refused",
          (unsigned long long)out.well_formed, (unsigned long long)out.refused_payloads);
    QVERIFY(out.well_formed > 0 && out.refused_payloads > 0);
  }
};

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::DecoderFuzzTest)
#include "decoder_fuzz_test.moc"
