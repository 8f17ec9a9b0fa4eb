#pragma once
/// Payload layouts of every message (PROTOCOL.md, "Payloads"): fixed-size little-endian
/// fields in the order of the structs in messages.h (Telemetry: an 18-byte head, then `count`
/// samples of 50 bytes). Encode* write into `out` and return the size (0 when `out` is too
/// small); Decode* return false, leaving *message unspecified, when the size is not exactly the
/// layout's or a field is invalid (an enum value out of range, a telemetry count of 0 or above
/// kMaxSamplesPerTelemetry, a non-finite double).
///
/// Message<T> gives each payload struct its MessageType, so that EncodeMessage / DecodeMessage
/// can be called generically.

#include <cstddef>
#include <cstdint>

#include "link/protocol/frame.h"
#include "link/protocol/messages.h"

namespace bps::link {

#define BPS_LINK_PAYLOAD(T)                                                         \
  std::size_t EncodePayload(const T& message, std::uint8_t* out, std::size_t capacity); \
  bool DecodePayload(const std::uint8_t* data, std::size_t size, T* message);

BPS_LINK_PAYLOAD(Hello)
BPS_LINK_PAYLOAD(HelloReply)
BPS_LINK_PAYLOAD(Heartbeat)
BPS_LINK_PAYLOAD(SetGains)
BPS_LINK_PAYLOAD(StartEpisode)
BPS_LINK_PAYLOAD(StopEpisode)
BPS_LINK_PAYLOAD(ResendTelemetry)
BPS_LINK_PAYLOAD(Telemetry)
BPS_LINK_PAYLOAD(EpisodeEnd)
BPS_LINK_PAYLOAD(Status)
BPS_LINK_PAYLOAD(Ack)
BPS_LINK_PAYLOAD(Error)
#undef BPS_LINK_PAYLOAD

/// Messages with an empty payload: EmergencyStop, ClearFault, Enable, Disable, Home,
/// StatusRequest.
struct EmptyPayload {};

template <typename T> struct MessageTraits;
#define BPS_LINK_TRAIT(T, TYPE) \
  template <> struct MessageTraits<T> { static constexpr MessageType kType = MessageType::TYPE; };
BPS_LINK_TRAIT(Hello, kHello)
BPS_LINK_TRAIT(HelloReply, kHelloReply)
BPS_LINK_TRAIT(Heartbeat, kHeartbeat)
BPS_LINK_TRAIT(SetGains, kSetGains)
BPS_LINK_TRAIT(StartEpisode, kStartEpisode)
BPS_LINK_TRAIT(StopEpisode, kStopEpisode)
BPS_LINK_TRAIT(ResendTelemetry, kResendTelemetry)
BPS_LINK_TRAIT(Telemetry, kTelemetry)
BPS_LINK_TRAIT(EpisodeEnd, kEpisodeEnd)
BPS_LINK_TRAIT(Status, kStatus)
BPS_LINK_TRAIT(Ack, kAck)
BPS_LINK_TRAIT(Error, kError)
#undef BPS_LINK_TRAIT

/// One whole frame for `message`: header fields from the arguments, payload from the codec.
/// Returns the frame size, 0 when `out` is too small.
template <typename T>
std::size_t EncodeMessage(const T& message, std::uint32_t session_id, std::uint32_t sequence,
                          std::uint8_t* out, std::size_t capacity) {
  std::uint8_t payload[kMaxPayload];
  const std::size_t size = EncodePayload(message, payload, sizeof payload);
  if (size == 0) return 0;
  FrameHeader header;
  header.type = MessageTraits<T>::kType;
  header.payload_size = static_cast<std::uint16_t>(size);
  header.session_id = session_id;
  header.sequence = sequence;
  return EncodeFrame(header, payload, size, out, capacity);
}

/// True for the types whose payload is empty (EmergencyStop, ClearFault, Enable, Disable, Home,
/// StatusRequest).
bool HasEmptyPayload(MessageType type);

/// True if the frame's payload decodes as its type's message (or is empty, for an empty type):
/// what a receiver checks before acting on a frame of any type.
bool IsWellFormed(const Frame& frame);

/// A frame with an empty payload of `type` (EmergencyStop, ClearFault, ...); 0 if `type` is not
/// one of them or `out` is too small.
std::size_t EncodeEmptyMessage(MessageType type, std::uint32_t session_id,
                               std::uint32_t sequence, std::uint8_t* out, std::size_t capacity);

/// Decodes a frame's payload as T; false if the frame is not a T or the payload is malformed.
template <typename T>
bool DecodeMessage(const Frame& frame, T* message) {
  if (frame.header.type != MessageTraits<T>::kType) return false;
  return DecodePayload(frame.payload, frame.header.payload_size, message);
}

}  // namespace bps::link
