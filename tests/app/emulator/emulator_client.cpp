#include "emulator_client.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "emulator_process.h"

namespace bps::test {

std::unique_ptr<EmulatorClient> EmulatorClient::Udp(int port, std::string* error) {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  sockaddr_in device = {};
  device.sin_family = AF_INET;
  device.sin_port = htons(static_cast<std::uint16_t>(port));
  device.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd < 0 || connect(fd, reinterpret_cast<const sockaddr*>(&device), sizeof device) != 0) {
    *error = std::string("udp client: ") + std::strerror(errno);
    if (fd >= 0) close(fd);
    return nullptr;
  }
  return std::unique_ptr<EmulatorClient>(new EmulatorClient(fd, true));
}

std::unique_ptr<EmulatorClient> EmulatorClient::Pty(const std::string& path, std::string* error) {
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  termios tio = {};
  if (fd < 0 || tcgetattr(fd, &tio) != 0) {
    *error = "pty client: " + path + ": " + std::strerror(errno);
    if (fd >= 0) close(fd);
    return nullptr;
  }
  cfmakeraw(&tio);
  tcsetattr(fd, TCSANOW, &tio);
  // Stale bytes the device wrote before we opened the line are the decoder's to skip.
  return std::unique_ptr<EmulatorClient>(new EmulatorClient(fd, false));
}

EmulatorClient::~EmulatorClient() {
  if (fd_ >= 0) close(fd_);
}

void EmulatorClient::SendRaw(const std::uint8_t* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      if (datagram_) break;
    } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
      break;  // ECONNREFUSED: the emulator is gone; the test sees no answer
    } else {
      Poll();  // the pty is full: drain our side so the device can write, then retry
    }
  }
  last_send_us_ = MonotonicMicroseconds();
}

std::vector<std::uint8_t> EmulatorClient::EmptyFrame(link::MessageType type) {
  std::vector<std::uint8_t> out(link::kMaxFrameSize);
  out.resize(link::EncodeEmptyMessage(type, session_id_, sequence_++, out.data(), out.size()));
  return out;
}

std::uint32_t EmulatorClient::SendEmpty(link::MessageType type) {
  const std::uint32_t sequence = sequence_;
  SendRaw(EmptyFrame(type));
  return sequence;
}

bool EmulatorClient::Handshake(int timeout_ms) {
  hello_done_ = false;
  const std::size_t errors_before = errors_.size();
  session_id_ = 0;
  sequence_ = 1;
  link::Hello hello;
  hello.client_nonce = ++nonce_;
  Send(hello);
  PumpUntil([&] { return hello_done_ || errors_.size() > errors_before; }, timeout_ms);
  return hello_done_;
}

std::optional<link::Ack> EmulatorClient::AwaitAck(std::uint32_t sequence, int timeout_ms) {
  std::optional<link::Ack> found;
  PumpUntil(
      [&] {
        for (const link::Ack& ack : acks_)
          if (ack.acked_sequence == sequence) found = ack;
        return found.has_value();
      },
      timeout_ms);
  return found;
}

std::optional<link::Status> EmulatorClient::RequestStatus(int timeout_ms) {
  const std::size_t before = statuses_.size();
  SendEmpty(link::MessageType::kStatusRequest);
  if (!PumpUntil([&] { return statuses_.size() > before; }, timeout_ms)) return std::nullopt;
  return statuses_.back();
}

void EmulatorClient::Handle(const link::Frame& frame) {
  ++frames_received_;
  switch (frame.header.type) {
    case link::MessageType::kHelloReply: {
      link::HelloReply reply;
      if (link::DecodeMessage(frame, &reply) && reply.client_nonce == nonce_) {
        hello_reply_ = reply;
        session_id_ = reply.session_id;
        hello_done_ = true;
      }
      break;
    }
    case link::MessageType::kHeartbeat: {
      link::Heartbeat beat;
      if (link::DecodeMessage(frame, &beat)) {
        device_state_ = beat.state;
        device_fault_ = beat.fault;
        device_flags_ = beat.flags;
        last_device_time_us_ = beat.sender_time_us;
      }
      break;
    }
    case link::MessageType::kTelemetry: {
      link::Telemetry t;
      if (!link::DecodeMessage(frame, &t)) break;
      for (int i = 0; i < t.count; ++i) {
        ReceivedSample s;
        s.sample = t.samples[i];
        s.device_time_us = t.device_time_us + 1000u * static_cast<std::uint64_t>(i);
        s.episode_id = t.episode_id;
        s.tick = t.first_tick == 0 ? 0 : t.first_tick + static_cast<std::uint32_t>(i);
        s.state = t.state;
        samples_.push_back(s);
      }
      device_state_ = t.state;
      device_flags_ = t.samples[t.count - 1].flags;
      break;
    }
    case link::MessageType::kAck: {
      link::Ack ack;
      if (link::DecodeMessage(frame, &ack)) {
        acks_.push_back(ack);
        device_state_ = ack.state;
        device_flags_ = ack.flags;
      }
      break;
    }
    case link::MessageType::kEpisodeEnd: {
      link::EpisodeEnd end;
      if (link::DecodeMessage(frame, &end)) episode_ends_.push_back(end);
      break;
    }
    case link::MessageType::kError: {
      link::Error e;
      if (link::DecodeMessage(frame, &e)) errors_.push_back(e);
      break;
    }
    case link::MessageType::kStatus: {
      link::Status s;
      if (link::DecodeMessage(frame, &s)) {
        statuses_.push_back(s);
        device_state_ = s.state;
        device_fault_ = s.fault;
        device_flags_ = s.flags;
      }
      break;
    }
    default:
      break;
  }
}

void EmulatorClient::Poll() {
  std::uint8_t buffer[65536];
  for (;;) {
    const ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n <= 0) break;
    decoder_.Feed(buffer, static_cast<std::size_t>(n));
    link::Frame frame;
    while (decoder_.Next(&frame)) Handle(frame);
    if (datagram_) decoder_.EndOfDatagram();
  }
  const std::uint64_t now = MonotonicMicroseconds();
  if (heartbeats_ && session_id_ != 0 && now - last_heartbeat_us_ >= 20000) {
    last_heartbeat_us_ = now;
    link::Heartbeat beat;
    beat.sender_time_us = now;
    beat.echo_time_us = last_device_time_us_;
    SendRaw(Frame(beat));
  }
}

void EmulatorClient::Pump(int ms) {
  PumpUntil([] { return false; }, ms);
}

bool EmulatorClient::PumpUntil(const std::function<bool()>& done, int timeout_ms) {
  const std::uint64_t end = MonotonicMicroseconds() + 1000u * static_cast<std::uint64_t>(timeout_ms);
  for (;;) {
    Poll();
    if (done()) return true;
    if (MonotonicMicroseconds() >= end) return false;
    const timespec nap{0, 500000};  // 0.5 ms: the device's frames come at most 1 kHz
    nanosleep(&nap, nullptr);
  }
}

}  // namespace bps::test
