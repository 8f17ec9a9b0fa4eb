// libFuzzer target for the link's receive path (built with clang only: tests/fuzz/CMakeLists.txt).
// The first input byte picks the feeding mode (a serial stream in chunks whose sizes come from
// the input, or one datagram); the rest is fed to a StreamDecoder. Aborts if the decoder
// returns a frame without a valid header and CRC, if a payload that decodes does not re-encode
// to its own bytes, if IsWellFormed disagrees with the typed decoders, or if the bytes do not
// add up (fed == returned + dropped + buffered).
//
//   clang++ -std=c++20 -g -O1 -fsanitize=fuzzer,address -Icore tests/fuzz/link_decoder_fuzzer.cpp \
//       core/link/protocol/*.cpp -o link_decoder_fuzzer && ./link_decoder_fuzzer -max_total_time=60

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "link/protocol/frame.h"
#include "link/protocol/payload_codec.h"

namespace {

using namespace bps::link;

void Check(bool condition) {
  if (!condition) std::abort();
}

template <typename T>
void CheckCanonical(const Frame& frame, bool* decoded) {
  T message;
  if (!DecodeMessage(frame, &message)) return;
  *decoded = true;
  std::uint8_t out[kMaxPayload];
  const std::size_t size = EncodePayload(message, out, sizeof out);
  Check(size == frame.header.payload_size && std::memcmp(out, frame.payload, size) == 0);
}

void CheckFrame(const Frame& frame) {
  const std::uint8_t* start = frame.payload - kHeaderSize;
  const std::size_t n = frame.header.payload_size;
  Check(start[0] == kStartMarker0 && start[1] == kStartMarker1);
  Check(frame.header.version == kProtocolVersion && n <= kMaxPayload);
  Check(IsKnownMessageType(static_cast<std::uint8_t>(frame.header.type)));
  std::uint32_t stored = 0;
  for (int i = 0; i < 4; ++i) stored |= std::uint32_t{start[kHeaderSize + n + i]} << (8 * i);
  Check(FrameCrc(start + 2, kHeaderSize - 2 + n) == stored);
  bool decoded = false;
  CheckCanonical<Hello>(frame, &decoded);
  CheckCanonical<HelloReply>(frame, &decoded);
  CheckCanonical<Heartbeat>(frame, &decoded);
  CheckCanonical<SetGains>(frame, &decoded);
  CheckCanonical<StartEpisode>(frame, &decoded);
  CheckCanonical<StopEpisode>(frame, &decoded);
  CheckCanonical<ResendTelemetry>(frame, &decoded);
  CheckCanonical<Telemetry>(frame, &decoded);
  CheckCanonical<EpisodeEnd>(frame, &decoded);
  CheckCanonical<Status>(frame, &decoded);
  CheckCanonical<Ack>(frame, &decoded);
  CheckCanonical<Error>(frame, &decoded);
  Check(IsWellFormed(frame) == (decoded || (HasEmptyPayload(frame.header.type) && n == 0)));
}

void Drain(StreamDecoder& decoder, std::uint64_t* returned) {
  Frame frame;
  while (decoder.Next(&frame)) {
    CheckFrame(frame);
    ++*returned;
  }
  const DecoderCounters& c = decoder.counters();
  Check(c.bytes == c.frame_bytes + c.dropped_bytes + decoder.buffered());
  Check(c.frames == *returned);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  ++data;
  --size;
  static StreamDecoder decoder;  // large buffer: not on the stack; reset per input
  decoder = StreamDecoder();
  std::uint64_t returned = 0;
  if (mode & 1) {
    decoder.Feed(data, size);
    Drain(decoder, &returned);
    decoder.EndOfDatagram();
    Check(decoder.buffered() == 0);
  } else {
    // Chunk sizes 1 .. 64 cycled from the mode byte's other bits.
    std::size_t pos = 0;
    std::uint32_t state = mode | 0x100u;
    while (pos < size) {
      state = state * 1103515245u + 12345u;
      const std::size_t chunk = 1 + ((state >> 16) & 63);
      const std::size_t n = chunk < size - pos ? chunk : size - pos;
      decoder.Feed(data + pos, n);
      pos += n;
      Drain(decoder, &returned);
    }
  }
  const DecoderCounters& c = decoder.counters();
  Check(c.bytes == c.frame_bytes + c.dropped_bytes + decoder.buffered());
  return 0;
}
