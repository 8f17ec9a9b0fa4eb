#pragma once
/// Framing of the pantograph link (PROTOCOL.md, "Frames"): every message travels as
///
///   offset size  field
///        0    2  start marker 0xA5 0x5A
///        2    1  protocol version (kProtocolVersion)
///        3    1  message type (MessageType)
///        4    2  payload length N, little-endian, <= kMaxPayload
///        6    4  session id (0 for Hello and for a device's reply to a frame without session)
///       10    4  sequence number, per sender and session, starting at 1, +1 per frame
///       14    N  payload (payload_codec.h)
///   14 + N    4  CRC-32 (IEEE 802.3, Boost's crc_32_type) of bytes 2 .. 13 + N, little-endian
///
/// The decoder works on a byte stream (serial) and on datagrams (UDP: feed each datagram, then
/// EndOfDatagram). It never allocates: its buffer is fixed. Frames it returns have a correct
/// CRC, a known type and the supported version; everything else is dropped and counted.

#include <cstddef>
#include <cstdint>

#include "link/protocol/messages.h"

namespace bps::link {

inline constexpr std::uint8_t kStartMarker0 = 0xA5;
inline constexpr std::uint8_t kStartMarker1 = 0x5A;
inline constexpr std::size_t kHeaderSize = 14;
inline constexpr std::size_t kCrcSize = 4;
inline constexpr std::size_t kMaxPayload = 1024;
inline constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kCrcSize;

/// CRC-32/IEEE (poly 0x04C11DB7 reflected, init and xorout 0xFFFFFFFF; check("123456789") =
/// 0xCBF43926).
std::uint32_t FrameCrc(const std::uint8_t* data, std::size_t size);

struct FrameHeader {
  std::uint8_t version = kProtocolVersion;
  MessageType type = MessageType::kHeartbeat;
  std::uint16_t payload_size = 0;
  std::uint32_t session_id = 0;
  std::uint32_t sequence = 0;
};

/// A decoded frame; `payload` points into the decoder's buffer and stays valid until the next
/// Feed / Next / EndOfDatagram call.
struct Frame {
  FrameHeader header;
  const std::uint8_t* payload = nullptr;
};

/// Writes header, payload and CRC into `out` (capacity `out_capacity`); returns the frame's
/// size, or 0 if the payload is too large or `out` too small.
std::size_t EncodeFrame(const FrameHeader& header, const std::uint8_t* payload,
                        std::size_t payload_size, std::uint8_t* out, std::size_t out_capacity);

/// What the decoder dropped, and why. Counters only grow. Every byte fed is, at any moment,
/// in exactly one place:
///
///   bytes == frame_bytes + dropped_bytes + StreamDecoder::buffered()
///
/// Each dropped candidate frame is counted once, in exactly one of crc_errors, truncated,
/// oversized, bad_version, unknown_type; garbage_bytes counts the bytes skipped between
/// frames (it includes the rest of a candidate refused after its start marker).
struct DecoderCounters {
  std::uint64_t frames = 0;          ///< valid frames returned
  std::uint64_t bytes = 0;           ///< bytes fed
  std::uint64_t frame_bytes = 0;     ///< bytes of the valid frames returned
  std::uint64_t dropped_bytes = 0;   ///< bytes discarded, for whatever reason
  std::uint64_t garbage_bytes = 0;   ///< skipped while looking for a start marker
  std::uint64_t crc_errors = 0;      ///< a complete candidate whose CRC does not match
  std::uint64_t truncated = 0;       ///< a frame cut short (datagram end, or a new frame inside)
  std::uint64_t oversized = 0;       ///< a length field above kMaxPayload
  std::uint64_t bad_version = 0;     ///< a start marker followed by another version
  std::uint64_t unknown_type = 0;    ///< a frame with a correct CRC and an unknown type
};

/// Resynchronisation (PROTOCOL.md, "Receiving"): the decoder looks for the start marker, then
/// checks the version and the length, then waits for the whole frame and checks the CRC. A
/// candidate refused at any step gives up only its first byte, and the search restarts right
/// after it, so a frame that follows garbage, a false start marker or a damaged frame is found.
/// A candidate still incomplete while a complete frame with a correct CRC starts inside it is
/// counted as truncated and skipped at once: on a serial line, a lost byte must not hold back
/// the frames behind it until a kMaxFrameSize worth of bytes has arrived.
class StreamDecoder {
 public:
  /// Appends bytes. If the buffer would overflow, the oldest unparsed bytes are discarded
  /// (counted as garbage), never the call. Nothing is lost if at most kMaxFrameSize bytes are
  /// fed between loops of Next until false.
  void Feed(const std::uint8_t* data, std::size_t size);
  /// The next valid frame, if one is complete. Call until it returns false after each Feed.
  bool Next(Frame* frame);
  /// UDP: the datagram is over; a partial frame left in the buffer is counted as truncated and
  /// dropped (bytes before its start marker as garbage).
  void EndOfDatagram();
  /// Drops everything buffered (e.g. after reconnecting), keeping the counters.
  void Reset();
  const DecoderCounters& counters() const { return counters_; }
  /// Bytes fed and neither returned nor dropped yet.
  std::size_t buffered() const { return end_ - begin_; }

 private:
  std::uint8_t buffer_[2 * kMaxFrameSize];
  std::size_t begin_ = 0, end_ = 0;  // unparsed bytes are buffer_[begin_, end_)
  DecoderCounters counters_;
};

/// Sequence numbers of one sender within one session: the receiver's view.
class SequenceTracker {
 public:
  enum class Verdict {
    kNext,    ///< the expected number, or the first of the session
    kGap,     ///< later than expected: frames were lost (accepted; gap() says how many)
    kReplay,  ///< equal to or older than one already seen: drop it
  };
  /// Sequence 0 is never valid (numbers start at 1): always kReplay. Numbers do not wrap: a
  /// sender opens a new session before 2^32 - 1 (49 days at 1000 frames/s).
  Verdict Classify(std::uint32_t sequence);
  /// Frames missing before the last kGap.
  std::uint32_t gap() const { return last_gap_; }
  std::uint64_t gaps_total() const { return gaps_total_; }  ///< frames lost, summed
  std::uint64_t replays() const { return replays_; }
  void Reset();

 private:
  bool started_ = false;
  std::uint32_t last_ = 0;
  std::uint32_t last_gap_ = 0;
  std::uint64_t gaps_total_ = 0;
  std::uint64_t replays_ = 0;
};

}  // namespace bps::link
