// The frame codec and the streaming decoder: the CRC's check value, frames fed whole, byte by
// byte and in random splits, resynchronisation after garbage, each kind of bad frame counted
// in its own counter and never returned, and the sequence tracker.

#include <QTest>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "link/protocol/frame.h"
#include "link/protocol/payload_codec.h"

namespace bps::link {
namespace {

using Bytes = std::vector<std::uint8_t>;

// A heartbeat frame whose fields depend on `i`, so that frames differ.
Bytes HeartbeatFrame(std::uint32_t i) {
  Heartbeat hb;
  hb.sender_time_us = 1000003ull * i;
  hb.echo_time_us = 999ull * i;
  hb.state = DeviceState::kReady;
  hb.flags = static_cast<std::uint16_t>(i);
  Bytes out(kMaxFrameSize);
  out.resize(EncodeMessage(hb, 0x1234u, i + 1, out.data(), out.size()));
  return out;
}

// A frame with a correct CRC over whatever header bytes are given (for bad versions and
// unknown types, which EncodeFrame does not refuse).
Bytes RawFrame(std::uint8_t version, std::uint8_t type, const Bytes& payload) {
  FrameHeader header;
  header.version = version;
  header.type = static_cast<MessageType>(type);
  header.sequence = 7;
  Bytes out(kMaxFrameSize);
  out.resize(EncodeFrame(header, payload.data(), payload.size(), out.data(), out.size()));
  return out;
}

// Feeds `bytes` in chunks of the given sizes, draining after each; returns the frames' bytes.
std::vector<Bytes> FeedChunks(StreamDecoder& decoder, const Bytes& bytes,
                              const std::vector<std::size_t>& chunks) {
  std::vector<Bytes> frames;
  std::size_t pos = 0;
  for (std::size_t chunk : chunks) {
    decoder.Feed(bytes.data() + pos, chunk);
    pos += chunk;
    Frame frame;
    while (decoder.Next(&frame)) {
      const std::uint8_t* start = frame.payload - kHeaderSize;
      frames.emplace_back(start, start + kHeaderSize + frame.header.payload_size + kCrcSize);
    }
  }
  return frames;
}

std::vector<Bytes> FeedAll(StreamDecoder& decoder, const Bytes& bytes) {
  return FeedChunks(decoder, bytes, {bytes.size()});
}

// Every byte fed is in a returned frame, dropped, or still buffered.
bool BytesAddUp(const StreamDecoder& d) {
  const DecoderCounters& c = d.counters();
  return c.bytes == c.frame_bytes + c.dropped_bytes + d.buffered();
}

Bytes Concat(const std::vector<Bytes>& parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::uint64_t RefusedCandidates(const DecoderCounters& c) {
  return c.crc_errors + c.truncated + c.oversized + c.bad_version + c.unknown_type;
}

}  // namespace

class FrameTest : public QObject {
  Q_OBJECT

 private slots:
  void crcCheckValue() {
    const char* check = "123456789";
    QCOMPARE(FrameCrc(reinterpret_cast<const std::uint8_t*>(check), 9), 0xCBF43926u);
  }

  void encodeLayout() {
    const std::uint8_t payload[3] = {0x11, 0x22, 0x33};
    FrameHeader header;
    header.type = MessageType::kStopEpisode;
    header.session_id = 0x04030201u;
    header.sequence = 0x08070605u;
    std::uint8_t out[kMaxFrameSize];
    const std::size_t size = EncodeFrame(header, payload, 3, out, sizeof out);
    QCOMPARE(size, kHeaderSize + 3 + kCrcSize);
    const std::uint8_t head[] = {0xA5, 0x5A, kProtocolVersion, 0x12, 3, 0, 1, 2, 3, 4,
                                 5, 6, 7, 8, 0x11, 0x22, 0x33};
    QVERIFY(std::memcmp(out, head, sizeof head) == 0);
    const std::uint32_t crc = FrameCrc(out + 2, kHeaderSize - 2 + 3);
    QCOMPARE(out[17], static_cast<std::uint8_t>(crc));
    QCOMPARE(out[20], static_cast<std::uint8_t>(crc >> 24));
    // Too small an output, too large a payload: refused, nothing claimed written.
    QCOMPARE(EncodeFrame(header, payload, 3, out, size - 1), std::size_t{0});
    static std::uint8_t big[kMaxPayload + 1];
    static std::uint8_t big_out[kMaxFrameSize + 1];
    QCOMPARE(EncodeFrame(header, big, kMaxPayload + 1, big_out, sizeof big_out), std::size_t{0});
    QCOMPARE(EncodeFrame(header, big, kMaxPayload, big_out, sizeof big_out), kMaxFrameSize);
  }

  void decodesWholeFramesWithTheirHeader() {
    StreamDecoder d;
    const Bytes stream = Concat({HeartbeatFrame(0), HeartbeatFrame(1), HeartbeatFrame(2)});
    d.Feed(stream.data(), stream.size());
    for (std::uint32_t i = 0; i < 3; ++i) {
      Frame frame;
      QVERIFY(d.Next(&frame));
      QCOMPARE(frame.header.type, MessageType::kHeartbeat);
      QCOMPARE(frame.header.session_id, 0x1234u);
      QCOMPARE(frame.header.sequence, i + 1);
      Heartbeat hb;
      QVERIFY(DecodeMessage(frame, &hb));
      QCOMPARE(hb.sender_time_us, 1000003ull * i);
    }
    Frame frame;
    QVERIFY(!d.Next(&frame));
    QCOMPARE(d.counters().frames, std::uint64_t{3});
    QCOMPARE(RefusedCandidates(d.counters()), std::uint64_t{0});
    QCOMPARE(d.counters().garbage_bytes, std::uint64_t{0});
    QVERIFY(BytesAddUp(d));
  }

  void byteByByteAndRandomSplits() {
    std::vector<Bytes> frames;
    for (std::uint32_t i = 0; i < 50; ++i) frames.push_back(HeartbeatFrame(i));
    const Bytes stream = Concat(frames);
    {
      StreamDecoder d;
      const auto got = FeedChunks(d, stream, std::vector<std::size_t>(stream.size(), 1));
      QCOMPARE(got, frames);
      QVERIFY(BytesAddUp(d));
      QCOMPARE(d.buffered(), std::size_t{0});
    }
    std::mt19937_64 rng(15);
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<std::size_t> chunks;
      std::size_t left = stream.size();
      while (left > 0) {
        const std::size_t c =
            std::min<std::size_t>(left, std::uniform_int_distribution<std::size_t>(1, 100)(rng));
        chunks.push_back(c);
        left -= c;
      }
      StreamDecoder d;
      QCOMPARE(FeedChunks(d, stream, chunks), frames);
      QCOMPARE(d.counters().dropped_bytes, std::uint64_t{0});
    }
  }

  void resyncsAfterGarbageWithFalseStartMarkers() {
    // Garbage with false start markers: one with a bad version, one with a good version and a
    // long length (the decoder must not wait for it once the real frame behind it is
    // complete), and trailing marker bytes.
    const Bytes garbage = {0x00, 0xA5, 0x5A, 0x09, 0xA5, 0x5A, kProtocolVersion, 0x03,
                           0xF0, 0x03, 0x77, 0xA5, 0xA5};
    const Bytes frame = HeartbeatFrame(9);
    const Bytes stream = Concat({garbage, frame, garbage, frame});
    for (std::size_t chunk : {std::size_t{1}, std::size_t{7}, stream.size()}) {
      StreamDecoder d;
      std::vector<std::size_t> chunks(stream.size() / chunk, chunk);
      if (stream.size() % chunk) chunks.push_back(stream.size() % chunk);
      const auto got = FeedChunks(d, stream, chunks);
      QCOMPARE(got.size(), std::size_t{2});
      QCOMPARE(got[0], frame);
      QCOMPARE(got[1], frame);
      QVERIFY(d.counters().garbage_bytes > 0);
      // The false marker with the long length, cut short by the real frame: truncated.
      QCOMPARE(d.counters().truncated, std::uint64_t{2});
      QCOMPARE(d.counters().bad_version, std::uint64_t{2});
      QCOMPARE(d.counters().crc_errors, std::uint64_t{0});
      QVERIFY(BytesAddUp(d));
    }
  }

  void badCrcCountedNotReturned() {
    for (std::size_t flip : {std::size_t{3}, std::size_t{5}, std::size_t{20}, std::size_t{33}}) {
      Bytes bad = HeartbeatFrame(1);
      bad[flip] ^= 0x40;
      const Bytes good = HeartbeatFrame(2);
      StreamDecoder d;
      const auto got = FeedAll(d, Concat({bad, good}));
      QCOMPARE(got.size(), std::size_t{1});
      QCOMPARE(got[0], good);
      const DecoderCounters& c = d.counters();
      if (flip == 5) {
        // The length's high byte: 0x40 << 8 + 20 bytes is oversized.
        QCOMPARE(c.oversized, std::uint64_t{1});
      } else {
        QCOMPARE(c.crc_errors, std::uint64_t{1});
      }
      QCOMPARE(RefusedCandidates(c), std::uint64_t{1});
      QVERIFY(BytesAddUp(d));
    }
  }

  void truncatedInStreamAndDatagram() {
    const Bytes full = HeartbeatFrame(3);
    const Bytes cut(full.begin(), full.end() - 5);
    const Bytes next = HeartbeatFrame(4);
    {
      // Stream: a frame cut short, the next one right behind it.
      StreamDecoder d;
      const auto got = FeedAll(d, Concat({cut, next}));
      QCOMPARE(got.size(), std::size_t{1});
      QCOMPARE(got[0], next);
      QCOMPARE(d.counters().truncated, std::uint64_t{1});
      QCOMPARE(RefusedCandidates(d.counters()), std::uint64_t{1});
      QVERIFY(BytesAddUp(d));
    }
    {
      // Datagrams: the cut frame's datagram ends; the next datagram is whole.
      StreamDecoder d;
      QVERIFY(FeedAll(d, cut).empty());
      d.EndOfDatagram();
      QCOMPARE(d.counters().truncated, std::uint64_t{1});
      QCOMPARE(d.buffered(), std::size_t{0});
      const auto got = FeedAll(d, next);
      d.EndOfDatagram();
      QCOMPARE(got.size(), std::size_t{1});
      QCOMPARE(d.counters().truncated, std::uint64_t{1});
      QCOMPARE(RefusedCandidates(d.counters()), std::uint64_t{1});
      QVERIFY(BytesAddUp(d));
      // Garbage alone at a datagram's end is garbage, not a truncated frame.
      const Bytes junk = {1, 2, 3, 0xA5};
      FeedAll(d, junk);
      d.EndOfDatagram();
      QCOMPARE(d.counters().truncated, std::uint64_t{1});
      QVERIFY(BytesAddUp(d));
    }
  }

  void oversizedBadVersionUnknownTypeEachInItsCounter() {
    Bytes oversized = {0xA5, 0x5A, kProtocolVersion, 0x03, 0x01, 0x04};  // 1025 bytes
    oversized.resize(40, 0x00);
    const Bytes bad_version = RawFrame(kProtocolVersion + 1, 0x03, Bytes(20, 0x11));
    const Bytes unknown = RawFrame(kProtocolVersion, 0x7F, Bytes(4, 0x22));
    const Bytes good = HeartbeatFrame(5);
    struct Case {
      const Bytes* bad;
      std::uint64_t DecoderCounters::*counter;
    };
    for (const Case& c : {Case{&oversized, &DecoderCounters::oversized},
                          Case{&bad_version, &DecoderCounters::bad_version},
                          Case{&unknown, &DecoderCounters::unknown_type}}) {
      StreamDecoder d;
      const auto got = FeedAll(d, Concat({*c.bad, good}));
      QCOMPARE(got.size(), std::size_t{1});
      QCOMPARE(got[0], good);
      QCOMPARE(d.counters().*c.counter, std::uint64_t{1});
      QCOMPARE(RefusedCandidates(d.counters()), std::uint64_t{1});
      QVERIFY(BytesAddUp(d));
    }
  }

  void overflowKeepsNewestBytes() {
    StreamDecoder d;
    const Bytes junk(5000, 0x00);
    d.Feed(junk.data(), junk.size());
    const Bytes good = HeartbeatFrame(6);
    const auto got = FeedAll(d, good);
    QCOMPARE(got.size(), std::size_t{1});
    QCOMPARE(d.counters().garbage_bytes, std::uint64_t{5000});
    QVERIFY(BytesAddUp(d));
    // Fed without draining, more than the buffer holds: the oldest bytes go, the call survives.
    StreamDecoder e;
    for (int i = 0; i < 200; ++i) {
      const Bytes f = HeartbeatFrame(static_cast<std::uint32_t>(i));
      e.Feed(f.data(), f.size());
    }
    QVERIFY(e.counters().dropped_bytes > 0);
    QVERIFY(BytesAddUp(e));
    Frame frame;
    int n = 0;
    while (e.Next(&frame)) ++n;
    QVERIFY(n > 0);
    QCOMPARE(frame.header.sequence, 200u);  // the newest frame survived
    QVERIFY(BytesAddUp(e));
    e.Reset();
    QCOMPARE(e.buffered(), std::size_t{0});
    QVERIFY(BytesAddUp(e));
  }

  void sequenceTracker() {
    SequenceTracker t;
    QCOMPARE(t.Classify(0), SequenceTracker::Verdict::kReplay);  // 0 is never valid
    QCOMPARE(t.Classify(5), SequenceTracker::Verdict::kNext);    // the first of the session
    QCOMPARE(t.Classify(6), SequenceTracker::Verdict::kNext);
    QCOMPARE(t.Classify(6), SequenceTracker::Verdict::kReplay);
    QCOMPARE(t.Classify(3), SequenceTracker::Verdict::kReplay);
    QCOMPARE(t.Classify(10), SequenceTracker::Verdict::kGap);
    QCOMPARE(t.gap(), 3u);
    QCOMPARE(t.Classify(9), SequenceTracker::Verdict::kReplay);  // late: older than 10
    QCOMPARE(t.Classify(11), SequenceTracker::Verdict::kNext);
    QCOMPARE(t.Classify(13), SequenceTracker::Verdict::kGap);
    QCOMPARE(t.gap(), 1u);
    QCOMPARE(t.gaps_total(), std::uint64_t{4});
    QCOMPARE(t.replays(), std::uint64_t{4});
    QCOMPARE(t.Classify(0xFFFFFFFFu), SequenceTracker::Verdict::kGap);
    QCOMPARE(t.Classify(0xFFFFFFFFu), SequenceTracker::Verdict::kReplay);
    t.Reset();
    QCOMPARE(t.replays(), std::uint64_t{0});
    QCOMPARE(t.Classify(1), SequenceTracker::Verdict::kNext);
  }
};

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::FrameTest)
#include "frame_test.moc"
