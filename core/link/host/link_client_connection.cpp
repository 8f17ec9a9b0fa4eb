// LinkClient's I/O thread: sending, the handshake, heartbeats, link loss and reconnection,
// and receiving (link_client_impl.h).

#include <cstring>

#include "link/host/link_client_impl.h"

namespace bps::link {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;
using Bytes = std::vector<std::uint8_t>;

void LinkClient::Impl::SendFrame(MessageType type, std::uint32_t session, const Bytes& payload,
                                 std::uint32_t* sequence_out) {
  if (!transport || !transport->is_open()) return;
  FrameHeader header;
  header.type = type;
  header.payload_size = static_cast<std::uint16_t>(payload.size());
  header.session_id = session;
  header.sequence = next_sequence++;
  if (sequence_out) *sequence_out = header.sequence;
  Bytes frame(kMaxFrameSize);
  const std::size_t size =
      EncodeFrame(header, payload.data(), payload.size(), frame.data(), frame.size());
  if (size == 0) return;
  frame.resize(size);
  transport->Send(std::move(frame));
  stats.FrameOut(Clock::now());
}

void LinkClient::Impl::SendHello() {
  Hello hello;
  hello.client_nonce = nonce;
  SendFrame(MessageType::kHello, 0, PayloadOf(hello));
  last_hello = Clock::now();
}

void LinkClient::Impl::SendHeartbeat(Clock::time_point now) {
  Heartbeat heartbeat;
  heartbeat.sender_time_us = NowMicroseconds(now);
  heartbeat.echo_time_us = device_time_us;
  SendFrame(MessageType::kHeartbeat, session_id, PayloadOf(heartbeat));
}

void LinkClient::Impl::CloseTransport() {
  if (transport) transport->Close();
  transport.reset();
}

void LinkClient::Impl::DoConnect(const LinkAddress& target) {
  DoDisconnect();
  address = target;
  h = LinkHealth();
  h.address = target.ToString();
  was_connected = false;
  transport = MakeTransport(
      io, target,
      [this](const std::uint8_t* data, std::size_t size, bool datagram) {
        OnReceive(data, size, datagram);
      },
      [this](const std::string& reason) { OnClosed(reason); });
  state = LinkState::kConnecting;
  Attempt(Clock::now());
  StartTicking();
  Publish();
}

void LinkClient::Impl::DoDisconnect() {
  FailCommands("disconnected");
  CloseTransport();
  address.reset();
  session_id = 0;
  state = LinkState::kDisconnected;
  Publish();
}

// One connection attempt: reopen the port if it is closed, then a Hello with a new nonce.
void LinkClient::Impl::Attempt(Clock::time_point now) {
  next_attempt = now + std::chrono::milliseconds(options.reconnect_ms);
  if (!transport) return;
  if (!transport->is_open()) {
    std::string error;
    if (!transport->Open(&error)) {
      h.last_error = error;
      return;
    }
    decoder.Reset();
  }
  nonce = nonce_rng();
  SendHello();
}

void LinkClient::Impl::LinkLost(const std::string& reason, bool retry_now) {
  state = LinkState::kLost;
  session_id = 0;
  h.last_error = "link lost: " + reason;
  FailCommands(h.last_error);
  next_attempt =
      retry_now ? Clock::now() : Clock::now() + std::chrono::milliseconds(options.reconnect_ms);
  Publish();
}

void LinkClient::Impl::OnClosed(const std::string& reason) {
  if (state == LinkState::kConnected) {
    LinkLost(reason, false);
  } else {
    h.last_error = reason;
    Publish();
  }
}

// Options::heartbeat_ms, shortened to a quarter of the device's watchdog once the handshake
// has told it (four heartbeats may be lost before the device faults).
std::chrono::milliseconds LinkClient::Impl::HeartbeatPeriod() const {
  int period = options.heartbeat_ms;
  if (state == LinkState::kConnected && h.limits.watchdog_ms > 0)
    period = std::min(period, std::max(1, h.limits.watchdog_ms / 4));
  return std::chrono::milliseconds(period);
}

void LinkClient::Impl::StartTicking() {
  if (ticking) return;
  ticking = true;
  tick_timer.expires_after(HeartbeatPeriod());
  tick_timer.async_wait([this](const boost::system::error_code& ec) { OnTick(ec); });
}

// Every heartbeat_ms while asked to be connected: heartbeats, link-loss detection,
// connection attempts and Hello resends, and the health snapshot.
void LinkClient::Impl::OnTick(const boost::system::error_code& ec) {
  ticking = false;
  if (ec || !address) return;
  const Clock::time_point now = Clock::now();
  if (state == LinkState::kConnected) {
    if (now - last_rx > std::chrono::milliseconds(options.link_loss_ms)) {
      LinkLost("no frame from the device for " + std::to_string(options.link_loss_ms) + " ms",
               false);
    } else {
      SendHeartbeat(now);
    }
  } else if (now >= next_attempt) {
    Attempt(now);
  } else if (transport && transport->is_open() &&
             now - last_hello >= std::chrono::milliseconds(options.command_timeout_ms)) {
    SendHello();  // the same nonce: the device answers a repeat with the same session
  }
  Publish();
  ticking = true;
  // Periodic, not drifting; after a stall, the next tick is one period from now.
  const auto period = HeartbeatPeriod();
  auto next = tick_timer.expiry() + period;
  if (next < now) next = now + period;
  tick_timer.expires_at(next);
  tick_timer.async_wait([this](const boost::system::error_code& e) { OnTick(e); });
}

void LinkClient::Impl::OnReceive(const std::uint8_t* data, std::size_t size, bool datagram) {
  // In frame-sized pieces, so that the decoder's fixed buffer never has to drop bytes.
  while (size > 0) {
    const std::size_t chunk = std::min(size, kMaxFrameSize);
    decoder.Feed(data, chunk);
    data += chunk;
    size -= chunk;
    Frame frame;
    while (decoder.Next(&frame)) OnFrame(frame);
  }
  if (datagram) decoder.EndOfDatagram();
  Publish();
}

void LinkClient::Impl::OnFrame(const Frame& frame) {
  const Clock::time_point now = Clock::now();
  switch (frame.header.type) {
    case MessageType::kHelloReply: return OnHelloReply(frame, now);
    case MessageType::kError: return OnError(frame, now);
    default: break;
  }
  if (state != LinkState::kConnected || frame.header.session_id != session_id) {
    ++wrong_session;
    return;
  }
  const SequenceTracker::Verdict verdict = device_sequence.Classify(frame.header.sequence);
  if (verdict == SequenceTracker::Verdict::kReplay) {
    ++replayed;
    return;
  }
  const std::uint32_t missing =
      verdict == SequenceTracker::Verdict::kGap ? device_sequence.gap() : 0;
  switch (frame.header.type) {
    case MessageType::kHeartbeat: {
      Heartbeat heartbeat;
      if (!DecodeMessage(frame, &heartbeat)) break;
      Accept(now, missing);
      device_time_us = heartbeat.sender_time_us;
      const std::uint64_t now_us = NowMicroseconds(now);
      if (heartbeat.echo_time_us != 0 && heartbeat.echo_time_us <= now_us)
        stats.RoundTrip(now, static_cast<double>(now_us - heartbeat.echo_time_us) / 1000.0);
      SetDevice(heartbeat.state, heartbeat.fault, heartbeat.flags);
      return;
    }
    case MessageType::kAck: {
      Ack ack;
      if (!DecodeMessage(frame, &ack)) break;
      Accept(now, missing);
      h.device_state = ack.state;
      h.flags = ack.flags;
      OnAck(ack, now);
      return;
    }
    case MessageType::kTelemetry: {
      Telemetry& telemetry = telemetry_buffer;
      if (!DecodeMessage(frame, &telemetry)) break;
      Accept(now, missing);
      // Resent samples (ResendTelemetry) are older than the latest and carry the state they
      // were recorded in: history, not the device's state now.
      if (telemetry.device_time_us >= last_telemetry_time_us) {
        last_telemetry_time_us = telemetry.device_time_us;
        h.device_state = telemetry.state;
        h.flags = telemetry.samples[telemetry.count - 1].flags;
        if (telemetry.episode_id != 0) last_episode_seen = telemetry.episode_id;
      }
      telemetry_handlers.Call(telemetry);
      return;
    }
    case MessageType::kEpisodeEnd: {
      EpisodeEnd end;
      if (!DecodeMessage(frame, &end)) break;
      Accept(now, missing);
      episode_end_handlers.Call(end);
      return;
    }
    case MessageType::kStatus: {
      Status status;
      if (!DecodeMessage(frame, &status)) break;
      Accept(now, missing);
      SetDevice(status.state, status.fault, status.flags);
      if (!commands.empty() && commands.front().type == MessageType::kStatusRequest &&
          commands.front().attempts > 0) {
        CommandResult result;
        result.acknowledged = true;
        result.state = status.state;
        result.flags = status.flags;
        CompleteFront(result);
      }
      return;
    }
    default: break;  // a host -> device type from the device: not for us
  }
  ++malformed;
}

// A valid frame of the session: the device is alive.
void LinkClient::Impl::Accept(Clock::time_point now, std::uint32_t missing) {
  last_rx = now;
  stats.FrameIn(now, missing);
}

void LinkClient::Impl::SetDevice(DeviceState device_state, FaultCause fault, std::uint16_t flags) {
  h.device_state = device_state;
  h.fault = fault;
  h.flags = flags;
}

void LinkClient::Impl::OnHelloReply(const Frame& frame, Clock::time_point now) {
  HelloReply reply;
  if (!DecodeMessage(frame, &reply)) {
    ++malformed;
    return;
  }
  if (state == LinkState::kConnected || state == LinkState::kDisconnected ||
      reply.client_nonce != nonce || reply.session_id == 0) {
    ++wrong_session;  // a late or foreign reply: not the session we asked for
    return;
  }
  if (was_connected) ++h.reconnects;
  was_connected = true;
  session_id = reply.session_id;
  device_sequence.Reset();
  last_telemetry_time_us = 0;
  stats.Clear();
  h.limits = reply.limits;
  h.capabilities = reply.capabilities;
  h.device_name.assign(reply.device_name, strnlen(reply.device_name, sizeof reply.device_name));
  h.last_error.clear();
  state = LinkState::kConnected;
  last_rx = now;
  SendHeartbeat(now);
  if (estop_active) SendEmergencyStop();
  Publish();
}

void LinkClient::Impl::OnError(const Frame& frame, Clock::time_point now) {
  Error error;
  if (!DecodeMessage(frame, &error)) {
    ++malformed;
    return;
  }
  const std::string where = address ? address->ToString() + ": " : std::string();
  switch (error.code) {
    case ErrorCode::kBusy:
      if (state == LinkState::kConnected) {
        LinkLost("the device says another host holds it", false);
      } else if (state != LinkState::kDisconnected) {
        state = LinkState::kRefused;
        h.last_error = where + "the device is busy: another host holds it";
        next_attempt = now + std::chrono::milliseconds(options.reconnect_ms);
      }
      break;
    case ErrorCode::kNoSession:
      // Our session expired on the device (its watchdog saw us silent): a new handshake now.
      if (state == LinkState::kConnected)
        LinkLost("the device has no session for us (it expired)", true);
      break;
    case ErrorCode::kBadVersion:
      h.last_error = where + "the device refused our protocol version";
      break;
    case ErrorCode::kMalformed:
      h.last_error = where + "the device could not decode a frame of ours";
      break;
  }
  Publish();
}

}  // namespace bps::link
