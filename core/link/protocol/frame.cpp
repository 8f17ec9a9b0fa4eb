#include "link/protocol/frame.h"

#include <boost/crc.hpp>

#include <cstring>

namespace bps::link {
namespace {

constexpr std::size_t kVersionOffset = 2;
constexpr std::size_t kTypeOffset = 3;
constexpr std::size_t kLengthOffset = 4;
constexpr std::size_t kSessionOffset = 6;
constexpr std::size_t kSequenceOffset = 10;
static_assert(kSequenceOffset + 4 == kHeaderSize);

std::uint16_t ReadU16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

std::uint32_t ReadU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

void WriteU16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}

void WriteU32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

bool IsStart(const std::uint8_t* p) { return p[0] == kStartMarker0 && p[1] == kStartMarker1; }

// What a candidate starting with a start marker at p (avail bytes buffered) is, as far as the
// bytes allow.
enum class Candidate {
  kNeedMore,    // not enough bytes to decide
  kBadVersion,
  kOversized,
  kBadCrc,      // complete, CRC wrong
  kValid,       // complete, CRC right (the type may still be unknown)
};

Candidate Classify(const std::uint8_t* p, std::size_t avail, std::size_t* frame_size) {
  if (avail <= kVersionOffset) return Candidate::kNeedMore;
  if (p[kVersionOffset] != kProtocolVersion) return Candidate::kBadVersion;
  if (avail < kLengthOffset + 2) return Candidate::kNeedMore;
  const std::size_t payload = ReadU16(p + kLengthOffset);
  if (payload > kMaxPayload) return Candidate::kOversized;
  *frame_size = kHeaderSize + payload + kCrcSize;
  if (avail < *frame_size) return Candidate::kNeedMore;
  const std::uint32_t crc = FrameCrc(p + kVersionOffset, kHeaderSize - kVersionOffset + payload);
  return ReadU32(p + kHeaderSize + payload) == crc ? Candidate::kValid : Candidate::kBadCrc;
}

}  // namespace

std::uint32_t FrameCrc(const std::uint8_t* data, std::size_t size) {
  boost::crc_32_type crc;
  crc.process_bytes(data, size);
  return crc.checksum();
}

std::size_t EncodeFrame(const FrameHeader& header, const std::uint8_t* payload,
                        std::size_t payload_size, std::uint8_t* out, std::size_t out_capacity) {
  if (payload_size > kMaxPayload || (payload_size > 0 && payload == nullptr)) return 0;
  const std::size_t size = kHeaderSize + payload_size + kCrcSize;
  if (out == nullptr || out_capacity < size) return 0;
  out[0] = kStartMarker0;
  out[1] = kStartMarker1;
  out[kVersionOffset] = header.version;
  out[kTypeOffset] = static_cast<std::uint8_t>(header.type);
  // The length field is the real payload size, whatever header.payload_size says.
  WriteU16(out + kLengthOffset, static_cast<std::uint16_t>(payload_size));
  WriteU32(out + kSessionOffset, header.session_id);
  WriteU32(out + kSequenceOffset, header.sequence);
  if (payload_size > 0) std::memcpy(out + kHeaderSize, payload, payload_size);
  WriteU32(out + kHeaderSize + payload_size,
           FrameCrc(out + kVersionOffset, kHeaderSize - kVersionOffset + payload_size));
  return size;
}

void StreamDecoder::Feed(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr || size == 0) return;
  counters_.bytes += size;
  constexpr std::size_t kCapacity = sizeof buffer_;
  if (size >= kCapacity) {
    // Only the newest kCapacity bytes can be kept.
    const std::size_t lost = buffered() + (size - kCapacity);
    counters_.garbage_bytes += lost;
    counters_.dropped_bytes += lost;
    std::memcpy(buffer_, data + (size - kCapacity), kCapacity);
    begin_ = 0;
    end_ = kCapacity;
    return;
  }
  if (end_ + size > kCapacity) {
    const std::size_t kept = buffered();
    if (kept + size > kCapacity) {
      const std::size_t lost = kept + size - kCapacity;
      counters_.garbage_bytes += lost;
      counters_.dropped_bytes += lost;
      begin_ += lost;
    }
    std::memmove(buffer_, buffer_ + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  std::memcpy(buffer_ + end_, data, size);
  end_ += size;
}

bool StreamDecoder::Next(Frame* frame) {
  for (;;) {
    // Skip to the next start marker; a lone first marker byte at the end may begin one.
    std::size_t skip = 0;
    while (begin_ + skip + 1 < end_ && !IsStart(buffer_ + begin_ + skip)) ++skip;
    if (begin_ + skip + 1 == end_ && buffer_[end_ - 1] != kStartMarker0) ++skip;
    counters_.garbage_bytes += skip;
    counters_.dropped_bytes += skip;
    begin_ += skip;
    const std::size_t avail = buffered();
    if (avail < 2) return false;

    const std::uint8_t* p = buffer_ + begin_;
    std::size_t size = 0;
    const Candidate kind = Classify(p, avail, &size);
    if (kind == Candidate::kValid) {
      if (!IsKnownMessageType(p[kTypeOffset])) {
        ++counters_.unknown_type;
        counters_.dropped_bytes += size;
        begin_ += size;
        continue;
      }
      if (frame != nullptr) {
        frame->header.version = p[kVersionOffset];
        frame->header.type = static_cast<MessageType>(p[kTypeOffset]);
        frame->header.payload_size = ReadU16(p + kLengthOffset);
        frame->header.session_id = ReadU32(p + kSessionOffset);
        frame->header.sequence = ReadU32(p + kSequenceOffset);
        frame->payload = p + kHeaderSize;
      }
      ++counters_.frames;
      counters_.frame_bytes += size;
      begin_ += size;
      return true;
    }
    if (kind == Candidate::kBadVersion || kind == Candidate::kOversized) {
      ++(kind == Candidate::kBadVersion ? counters_.bad_version : counters_.oversized);
      ++counters_.dropped_bytes;
      ++begin_;
      continue;
    }
    // kBadCrc or kNeedMore: does a complete valid frame start inside the candidate (or, while
    // the candidate's length is not yet known to be in the buffer, anywhere after it)?
    const std::size_t limit = kind == Candidate::kBadCrc ? size : avail;
    std::size_t inner = 0;
    for (std::size_t i = 2; i + 1 < limit && inner == 0; ++i) {
      std::size_t inner_size = 0;
      if (IsStart(p + i) && Classify(p + i, avail - i, &inner_size) == Candidate::kValid) {
        inner = i;
      }
    }
    if (inner != 0) {
      ++counters_.truncated;
      counters_.dropped_bytes += inner;
      begin_ += inner;
      continue;
    }
    if (kind == Candidate::kNeedMore) return false;
    ++counters_.crc_errors;
    ++counters_.dropped_bytes;
    ++begin_;
  }
}

void StreamDecoder::EndOfDatagram() {
  // Count garbage and a partial frame the way Next does: skip to a marker first.
  std::size_t skip = 0;
  while (begin_ + skip + 1 < end_ && !IsStart(buffer_ + begin_ + skip)) ++skip;
  if (begin_ + skip + 1 >= end_) skip = buffered();  // no marker: all of it is garbage
  counters_.garbage_bytes += skip;
  if (skip < buffered()) ++counters_.truncated;
  counters_.dropped_bytes += buffered();
  begin_ = end_ = 0;
}

void StreamDecoder::Reset() {
  counters_.dropped_bytes += buffered();
  counters_.garbage_bytes += buffered();
  begin_ = end_ = 0;
}

SequenceTracker::Verdict SequenceTracker::Classify(std::uint32_t sequence) {
  if (sequence == 0 || (started_ && sequence <= last_)) {
    ++replays_;
    return Verdict::kReplay;
  }
  const bool first = !started_;
  const std::uint32_t expected = last_ + 1;
  started_ = true;
  last_ = sequence;
  if (first || sequence == expected) return Verdict::kNext;
  last_gap_ = sequence - expected;
  gaps_total_ += last_gap_;
  return Verdict::kGap;
}

void SequenceTracker::Reset() { *this = SequenceTracker(); }

}  // namespace bps::link
