#pragma once
// A minimal host for the emulator's safety tests: the protocol codec (core/link/protocol) over
// a raw UDP socket or the emulator's pseudo-terminal, no Boost.Asio, no threads. It keeps every
// frame it receives, the telemetry samples and the acks, and sends a heartbeat every 20 ms
// while it pumps (unless told to fall silent).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "link/protocol/frame.h"
#include "link/protocol/messages.h"
#include "link/protocol/payload_codec.h"

namespace bps::test {

struct ReceivedSample {
  link::TelemetrySample sample;
  std::uint64_t device_time_us = 0;  ///< of this sample (the frame's time + 1 ms per sample)
  std::uint32_t episode_id = 0;
  std::uint32_t tick = 0;            ///< 1-based in the episode, 0 outside
  link::DeviceState state = link::DeviceState::kIdle;
};

class EmulatorClient {
 public:
  /// nullptr with *error.
  static std::unique_ptr<EmulatorClient> Udp(int port, std::string* error);
  static std::unique_ptr<EmulatorClient> Pty(const std::string& path, std::string* error);
  ~EmulatorClient();

  /// Sends bytes as they are (one datagram over UDP).
  void SendRaw(const std::uint8_t* data, std::size_t size);
  void SendRaw(const std::vector<std::uint8_t>& bytes) { SendRaw(bytes.data(), bytes.size()); }
  /// The frame for `message` with the session id and the next sequence number (consumed).
  template <typename T>
  std::vector<std::uint8_t> Frame(const T& message) {
    std::vector<std::uint8_t> out(link::kMaxFrameSize);
    out.resize(link::EncodeMessage(message, session_id_, sequence_++, out.data(), out.size()));
    return out;
  }
  std::vector<std::uint8_t> EmptyFrame(link::MessageType type);
  /// Sends `message`; returns its sequence number.
  template <typename T>
  std::uint32_t Send(const T& message) {
    const std::uint32_t sequence = sequence_;
    SendRaw(Frame(message));
    return sequence;
  }
  std::uint32_t SendEmpty(link::MessageType type);

  /// Hello -> HelloReply (sets the session id) or Error; false on timeout or Error (then
  /// last_error() says which).
  bool Handshake(int timeout_ms = 2000);
  /// Sends and waits for the Ack of that sequence number.
  template <typename T>
  std::optional<link::Ack> Command(const T& message, int timeout_ms = 1000) {
    return AwaitAck(Send(message), timeout_ms);
  }
  std::optional<link::Ack> CommandEmpty(link::MessageType type, int timeout_ms = 1000) {
    return AwaitAck(SendEmpty(type), timeout_ms);
  }
  std::optional<link::Ack> AwaitAck(std::uint32_t sequence, int timeout_ms);

  /// Reads what arrived and keeps it; sends the heartbeat when due.
  void Poll();
  /// Polls for `ms` milliseconds.
  void Pump(int ms);
  /// Polls until `done()` or the timeout; returns done().
  bool PumpUntil(const std::function<bool()>& done, int timeout_ms);

  void set_heartbeats(bool on) { heartbeats_ = on; }
  void set_session_id(std::uint32_t id) { session_id_ = id; }
  void set_sequence(std::uint32_t next) { sequence_ = next; }
  std::uint32_t session_id() const { return session_id_; }
  std::uint32_t next_sequence() const { return sequence_; }
  /// CLOCK_MONOTONIC us of the last frame this client sent.
  std::uint64_t last_send_us() const { return last_send_us_; }

  const link::HelloReply& hello_reply() const { return hello_reply_; }
  const std::vector<ReceivedSample>& samples() const { return samples_; }
  const std::vector<link::Ack>& acks() const { return acks_; }
  const std::vector<link::EpisodeEnd>& episode_ends() const { return episode_ends_; }
  const std::vector<link::Error>& errors() const { return errors_; }
  const std::vector<link::Status>& statuses() const { return statuses_; }
  /// The device's state and flags as last reported (heartbeat, ack, telemetry, status).
  link::DeviceState device_state() const { return device_state_; }
  std::uint16_t device_flags() const { return device_flags_; }
  link::FaultCause device_fault() const { return device_fault_; }
  const link::DecoderCounters& decoder_counters() const { return decoder_.counters(); }
  std::uint64_t frames_received() const { return frames_received_; }
  void ClearSamples() { samples_.clear(); }
  /// A fresh Status (StatusRequest answered), or nullopt on timeout.
  std::optional<link::Status> RequestStatus(int timeout_ms = 1000);

 private:
  EmulatorClient(int fd, bool datagram) : fd_(fd), datagram_(datagram) {}
  void Handle(const link::Frame& frame);

  int fd_ = -1;
  bool datagram_ = true;
  link::StreamDecoder decoder_;
  std::uint32_t session_id_ = 0;
  std::uint32_t sequence_ = 1;
  std::uint32_t nonce_ = 0x5eed;
  bool heartbeats_ = true;
  std::uint64_t last_heartbeat_us_ = 0, last_send_us_ = 0, last_device_time_us_ = 0;
  link::HelloReply hello_reply_;
  bool hello_done_ = false;
  std::vector<ReceivedSample> samples_;
  std::vector<link::Ack> acks_;
  std::vector<link::EpisodeEnd> episode_ends_;
  std::vector<link::Error> errors_;
  std::vector<link::Status> statuses_;
  link::DeviceState device_state_ = link::DeviceState::kIdle;
  link::FaultCause device_fault_ = link::FaultCause::kNone;
  std::uint16_t device_flags_ = 0;
  std::uint64_t frames_received_ = 0;
};

}  // namespace bps::test
