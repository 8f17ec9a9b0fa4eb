// The host's end of the link (link_client.h). Everything below Impl's public face runs on the
// one I/O thread; the public functions post to it, and health() reads a copy the I/O thread
// publishes under a mutex.

#include "link/host/link_client.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>

#include "link/host/link_client_statistics.h"
#include "link/protocol/frame.h"
#include "link/protocol/payload_codec.h"
#include "link/transport/byte_transport.h"

namespace bps::link {

const char* LinkStateName(LinkState state) {
  switch (state) {
    case LinkState::kDisconnected: return "disconnected";
    case LinkState::kConnecting: return "connecting";
    case LinkState::kConnected: return "connected";
    case LinkState::kLost: return "lost";
    case LinkState::kRefused: return "refused";
  }
  return "unknown";
}

namespace {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;
using Bytes = std::vector<std::uint8_t>;

template <typename T>
Bytes PayloadOf(const T& message) {
  std::uint8_t payload[kMaxPayload];
  const std::size_t size = EncodePayload(message, payload, sizeof payload);
  return Bytes(payload, payload + size);
}

// Handlers of one kind, keyed by id. Called with the mutex held, so that once RemoveHandler
// has returned on another thread the handler is neither running nor called again (the
// session's episode source removes its handler in its destructor). Recursive, so that a
// handler may add or remove handlers.
template <typename Arg>
class HandlerList {
 public:
  void Add(int id, std::function<void(const Arg&)> handler) {
    std::lock_guard lock(*mutex_);
    handlers_[id] = std::make_shared<std::function<void(const Arg&)>>(std::move(handler));
  }
  bool Remove(int id) {
    std::lock_guard lock(*mutex_);
    return handlers_.erase(id) > 0;
  }
  void Call(const Arg& arg) {
    std::lock_guard lock(*mutex_);
    if (handlers_.empty()) return;
    std::vector<std::shared_ptr<std::function<void(const Arg&)>>> current;
    for (const auto& [id, handler] : handlers_) current.push_back(handler);
    for (const auto& handler : current)
      if (*handler) (*handler)(arg);
  }
  void SetMutex(std::recursive_mutex* mutex) { mutex_ = mutex; }

 private:
  std::recursive_mutex* mutex_ = nullptr;
  std::map<int, std::shared_ptr<std::function<void(const Arg&)>>> handlers_;
};

}  // namespace

struct LinkClient::Impl {
  explicit Impl(Options options_in)
      : options(Sanitized(options_in)), work(asio::make_work_guard(io)), tick_timer(io), estop_timer(io),
        command_timer(io), epoch(Clock::now()),
        nonce_rng(static_cast<std::uint32_t>(epoch.time_since_epoch().count()) ^
                  static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(this))) {
    telemetry_handlers.SetMutex(&handler_mutex);
    episode_end_handlers.SetMutex(&handler_mutex);
    health_handlers.SetMutex(&handler_mutex);
    thread = std::thread([this] {
      io_thread_id = std::this_thread::get_id();
      io.run();
    });
  }

  // Periods and counts below 1 would spin the timers or never send.
  static Options Sanitized(Options o) {
    o.heartbeat_ms = std::max(1, o.heartbeat_ms);
    o.link_loss_ms = std::max(1, o.link_loss_ms);
    o.reconnect_ms = std::max(1, o.reconnect_ms);
    o.command_timeout_ms = std::max(1, o.command_timeout_ms);
    o.command_attempts = std::max(1, o.command_attempts);
    o.estop_resend_ms = std::max(1, o.estop_resend_ms);
    return o;
  }

  ~Impl() {
    asio::post(io, [this] {
      FailCommands("the link client was shut down");
      CloseTransport();
      tick_timer.cancel();
      estop_timer.cancel();
      command_timer.cancel();
      // Pending completion handlers are destroyed with io, never run: the transports' own
      // state outlives them (udp_transport.cpp), and nothing here is touched.
      io.stop();
    });
    thread.join();
  }

  // ---- State (I/O thread only) --------------------------------------------------------------

  struct Command {
    MessageType type = MessageType::kEnable;
    Bytes payload;
    CommandCallback done;
    int attempts = 0;
    std::vector<std::uint32_t> sequences;  // of every attempt: a late Ack of any one counts
    std::uint32_t episode_id = 0;          // StartEpisode's, for the retry rule
  };

  Options options;
  asio::io_context io;
  asio::executor_work_guard<asio::io_context::executor_type> work;
  asio::steady_timer tick_timer, estop_timer, command_timer;
  std::thread thread;
  std::atomic<std::thread::id> io_thread_id{};  // set by the thread itself
  const Clock::time_point epoch;  // our heartbeat clock's zero
  std::mt19937 nonce_rng;

  std::optional<LinkAddress> address;  // set while asked to be connected
  std::unique_ptr<ByteTransport> transport;
  StreamDecoder decoder;
  SequenceTracker device_sequence;
  LinkState state = LinkState::kDisconnected;
  bool was_connected = false;  // since Connect: a new session after this is a reconnect
  std::uint32_t session_id = 0;
  std::uint32_t next_sequence = 1;  // one counter for the client's life: always newer
  std::uint32_t nonce = 0;
  Clock::time_point last_rx, next_attempt, last_hello;
  std::uint64_t device_time_us = 0;  // the device's last heartbeat time, echoed back
  std::uint32_t last_episode_seen = 0;
  Telemetry telemetry_buffer;  // 800-odd bytes, decoded 100 times a second: not on the stack
  bool ticking = false;

  std::deque<Command> commands;  // the front one is in flight once its attempts > 0
  unsigned command_generation = 0;

  bool estop_active = false;
  Clock::time_point estop_requested;
  bool estop_timer_armed = false;

  LinkClientStatistics stats;
  std::uint64_t wrong_session = 0, replayed = 0, malformed = 0;
  LinkHealth h;  // the I/O thread's copy
  LinkState notified_link = LinkState::kDisconnected;
  DeviceState notified_device = DeviceState::kIdle;

  // ---- Shared with other threads ------------------------------------------------------------

  mutable std::mutex health_mutex;
  std::condition_variable health_changed;
  LinkHealth published;

  std::recursive_mutex handler_mutex;
  int next_handler_id = 1;
  HandlerList<Telemetry> telemetry_handlers;
  HandlerList<EpisodeEnd> episode_end_handlers;
  HandlerList<LinkHealth> health_handlers;
  std::function<void(Clock::time_point, Clock::time_point)> estop_handler;
  std::atomic<int> estop_requests_in_flight{0};  // EmergencyStop() calls not yet taken

  bool OnIoThread() const { return std::this_thread::get_id() == io_thread_id; }

  std::uint64_t NowMicroseconds(Clock::time_point now) const {
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(now - epoch).count());
  }

  // ---- Health -------------------------------------------------------------------------------

  void Publish() {
    const Clock::time_point now = Clock::now();
    h.link = state;
    h.session_id = session_id;
    h.frames_per_second_in = stats.frames_per_second_in(now);
    h.frames_per_second_out = stats.frames_per_second_out(now);
    h.loss_percent = stats.loss_percent(now);
    h.rtt_ms = stats.rtt_ms();
    h.rtt_ms_max = stats.rtt_ms_max(now);
    const DecoderCounters& d = decoder.counters();
    h.crc_errors = d.crc_errors;
    h.truncated = d.truncated;
    h.other_drops = d.oversized + d.bad_version + d.unknown_type + malformed + wrong_session +
                    replayed;
    h.garbage_bytes = d.garbage_bytes;
    h.estop_pending = estop_active;
    {
      std::lock_guard lock(health_mutex);
      published = h;
      // EmergencyStop() set it already; it stays set until the I/O thread has taken the
      // request (estop_active) and then seen the Ack.
      if (estop_requests_in_flight > 0) published.estop_pending = true;
    }
    health_changed.notify_all();
    if (state != notified_link || h.device_state != notified_device) {
      notified_link = state;
      notified_device = h.device_state;
      health_handlers.Call(h);
    }
  }

  // ---- Sending ------------------------------------------------------------------------------

  void SendFrame(MessageType type, std::uint32_t session, const Bytes& payload,
                 std::uint32_t* sequence_out = nullptr) {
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

  void SendHello() {
    Hello hello;
    hello.client_nonce = nonce;
    SendFrame(MessageType::kHello, 0, PayloadOf(hello));
    last_hello = Clock::now();
  }

  void SendHeartbeat(Clock::time_point now) {
    Heartbeat heartbeat;
    heartbeat.sender_time_us = NowMicroseconds(now);
    heartbeat.echo_time_us = device_time_us;
    SendFrame(MessageType::kHeartbeat, session_id, PayloadOf(heartbeat));
  }

  // ---- Connection ---------------------------------------------------------------------------

  void CloseTransport() {
    if (transport) transport->Close();
    transport.reset();
  }

  void DoConnect(const LinkAddress& target) {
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

  void DoDisconnect() {
    FailCommands("disconnected");
    CloseTransport();
    address.reset();
    session_id = 0;
    state = LinkState::kDisconnected;
    Publish();
  }

  // One connection attempt: reopen the port if it is closed, then a Hello with a new nonce.
  void Attempt(Clock::time_point now) {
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

  void LinkLost(const std::string& reason, bool retry_now) {
    state = LinkState::kLost;
    session_id = 0;
    h.last_error = "link lost: " + reason;
    FailCommands(h.last_error);
    next_attempt = retry_now ? Clock::now()
                             : Clock::now() + std::chrono::milliseconds(options.reconnect_ms);
    Publish();
  }

  void OnClosed(const std::string& reason) {
    if (state == LinkState::kConnected) {
      LinkLost(reason, false);
    } else {
      h.last_error = reason;
      Publish();
    }
  }

  // Options::heartbeat_ms, shortened to a quarter of the device's watchdog once the handshake
  // has told it (four heartbeats may be lost before the device faults).
  std::chrono::milliseconds HeartbeatPeriod() const {
    int period = options.heartbeat_ms;
    if (state == LinkState::kConnected && h.limits.watchdog_ms > 0)
      period = std::min(period, std::max(1, h.limits.watchdog_ms / 4));
    return std::chrono::milliseconds(period);
  }

  void StartTicking() {
    if (ticking) return;
    ticking = true;
    tick_timer.expires_after(HeartbeatPeriod());
    tick_timer.async_wait([this](const boost::system::error_code& ec) { OnTick(ec); });
  }

  // Every heartbeat_ms while asked to be connected: heartbeats, link-loss detection,
  // connection attempts and Hello resends, and the health snapshot.
  void OnTick(const boost::system::error_code& ec) {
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

  // ---- Receiving ----------------------------------------------------------------------------

  void OnReceive(const std::uint8_t* data, std::size_t size, bool datagram) {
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

  void OnFrame(const Frame& frame) {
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
        h.device_state = telemetry.state;
        h.flags = telemetry.samples[telemetry.count - 1].flags;
        if (telemetry.episode_id != 0) last_episode_seen = telemetry.episode_id;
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
      default:
        break;  // a host -> device type from the device: not for us
    }
    ++malformed;
  }

  // A valid frame of the session: the device is alive.
  void Accept(Clock::time_point now, std::uint32_t missing) {
    last_rx = now;
    stats.FrameIn(now, missing);
  }

  void SetDevice(DeviceState device_state, FaultCause fault, std::uint16_t flags) {
    h.device_state = device_state;
    h.fault = fault;
    h.flags = flags;
  }

  void OnHelloReply(const Frame& frame, Clock::time_point now) {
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
    stats.Clear();
    h.limits = reply.limits;
    h.capabilities = reply.capabilities;
    h.device_name.assign(reply.device_name,
                         strnlen(reply.device_name, sizeof reply.device_name));
    h.last_error.clear();
    state = LinkState::kConnected;
    last_rx = now;
    SendHeartbeat(now);
    if (estop_active) SendEmergencyStop();
    Publish();
  }

  void OnError(const Frame& frame, Clock::time_point now) {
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

  // ---- Commands -----------------------------------------------------------------------------

  void Enqueue(Command command) {
    if (state != LinkState::kConnected) {
      CommandResult result;
      result.error = std::string("not connected (") + LinkStateName(state) + ")";
      if (!h.last_error.empty()) result.error += ": " + h.last_error;
      if (command.done) command.done(result);
      return;
    }
    commands.push_back(std::move(command));
    if (commands.size() == 1) SendAttempt();
  }

  void SendAttempt() {
    Command& command = commands.front();
    ++command.attempts;
    std::uint32_t sequence = 0;
    SendFrame(command.type, session_id, command.payload, &sequence);
    command.sequences.push_back(sequence);
    const unsigned generation = ++command_generation;
    command_timer.expires_after(std::chrono::milliseconds(options.command_timeout_ms));
    command_timer.async_wait([this, generation](const boost::system::error_code& ec) {
      if (ec || generation != command_generation || commands.empty()) return;
      if (commands.front().attempts < options.command_attempts) {
        SendAttempt();
        return;
      }
      CommandResult result;
      result.error = std::string("no answer to ") + MessageTypeName(commands.front().type) +
                     " after " + std::to_string(options.command_attempts) + " attempts";
      CompleteFront(result);
    });
  }

  void OnAck(const Ack& ack, Clock::time_point now) {
    if (ack.acked_type == MessageType::kEmergencyStop) {
      OnEmergencyStopAck(ack, now);
      return;
    }
    if (commands.empty() || commands.front().attempts == 0) return;
    Command& command = commands.front();
    if (ack.acked_type != command.type ||
        std::find(command.sequences.begin(), command.sequences.end(), ack.acked_sequence) ==
            command.sequences.end())
      return;  // an Ack of something else (ResendTelemetry, an earlier command's late one)
    CommandResult result;
    result.acknowledged = true;
    result.result = ack.result;
    result.state = ack.state;
    result.flags = ack.flags;
    if (ack.result == AckResult::kWrongState && command.attempts > 1 &&
        EarlierAttemptDidIt(command, ack))
      result.result = AckResult::kOk;
    if (!result.ok())
      result.error = std::string(MessageTypeName(command.type)) + " refused: " +
                     AckResultName(ack.result) + " (device " + DeviceStateName(ack.state) + ")";
    CompleteFront(result);
  }

  // A resent command refused for the state is, when the state is the one the command leads
  // to, a command whose first Ack was lost: an earlier attempt was carried out (this host is
  // the only one that commands the device, and the device reaches these states from the
  // command's start state by that command only).
  bool EarlierAttemptDidIt(const Command& command, const Ack& ack) const {
    switch (command.type) {
      case MessageType::kEnable: return ack.state == DeviceState::kReady;
      case MessageType::kDisable:
      case MessageType::kClearFault: return ack.state == DeviceState::kIdle;
      case MessageType::kHome:
        return ack.state == DeviceState::kHoming ||
               (ack.state == DeviceState::kReady && (ack.flags & kFlagHomed) != 0);
      case MessageType::kStopEpisode: return ack.state == DeviceState::kReady;
      case MessageType::kStartEpisode:
        // Running, and running ours: its telemetry has arrived.
        return ack.state == DeviceState::kRunning && last_episode_seen == command.episode_id;
      default: return false;
    }
  }

  void CompleteFront(const CommandResult& result) {
    ++command_generation;
    command_timer.cancel();
    CommandCallback done = std::move(commands.front().done);
    commands.pop_front();
    if (done) done(result);
    if (!commands.empty() && commands.front().attempts == 0) SendAttempt();
  }

  void FailCommands(const std::string& why) {
    ++command_generation;
    command_timer.cancel();
    std::deque<Command> failed;
    failed.swap(commands);
    CommandResult result;
    result.error = why;
    for (Command& command : failed)
      if (command.done) command.done(result);
  }

  // ---- Posting from other threads ---------------------------------------------------------

  void Post(MessageType type, Bytes payload, CommandCallback done,
            std::uint32_t episode_id = 0) {
    Command command;
    command.type = type;
    command.payload = std::move(payload);
    command.done = std::move(done);
    command.episode_id = episode_id;
    asio::post(io, [this, command = std::move(command)]() mutable {
      Enqueue(std::move(command));
    });
  }

  // Runs `start(done)` and waits for `done`. The bound is a safety net: every command ends
  // within its attempts (or at once when the link goes down), so it is never reached unless
  // the client is being destroyed.
  template <typename Start>
  CommandResult RunSync(Start start) {
    CommandResult result;
    if (OnIoThread()) {
      result.error = "a blocking command was called on the link's own I/O thread";
      return result;
    }
    auto promise = std::make_shared<std::promise<CommandResult>>();
    std::future<CommandResult> future = promise->get_future();
    start([promise](const CommandResult& r) { promise->set_value(r); });
    const auto bound = std::chrono::milliseconds(options.command_attempts *
                                                 options.command_timeout_ms) +
                       std::chrono::seconds(2);
    if (future.wait_for(bound) != std::future_status::ready) {
      result.error = "no result from the link client within " +
                     std::to_string(bound.count()) + " ms";
      return result;
    }
    try {
      return future.get();
    } catch (const std::future_error&) {
      result.error = "the link client was shut down";
      return result;
    }
  }

  // ---- Emergency stop -----------------------------------------------------------------------

  void StartEmergencyStop(Clock::time_point requested) {
    if (!estop_active) {
      estop_active = true;
      estop_requested = requested;
    }
    --estop_requests_in_flight;
    SendEmergencyStop();
    Publish();
  }

  void SendEmergencyStop() {
    if (!estop_active || state != LinkState::kConnected) return;
    SendFrame(MessageType::kEmergencyStop, session_id, Bytes());
    if (estop_timer_armed) return;
    estop_timer_armed = true;
    estop_timer.expires_after(std::chrono::milliseconds(options.estop_resend_ms));
    estop_timer.async_wait([this](const boost::system::error_code& ec) {
      estop_timer_armed = false;
      if (!ec) SendEmergencyStop();
    });
  }

  void OnEmergencyStopAck(const Ack& ack, Clock::time_point now) {
    if (!estop_active || ack.state != DeviceState::kEStopped ||
        (ack.flags & kFlagTorqueZero) == 0)
      return;  // keep re-sending until the device says it is stopped with torques zero
    estop_active = false;
    estop_timer.cancel();
    std::function<void(Clock::time_point, Clock::time_point)> handler;
    {
      std::lock_guard lock(handler_mutex);
      handler = estop_handler;
    }
    Publish();
    if (handler) handler(estop_requested, now);
  }
};

// ---- The public face ------------------------------------------------------------------------

LinkClient::LinkClient() : LinkClient(Options()) {}
LinkClient::LinkClient(Options options) : impl_(std::make_unique<Impl>(options)) {}
LinkClient::~LinkClient() = default;

void LinkClient::Connect(const LinkAddress& address) {
  asio::post(impl_->io, [impl = impl_.get(), address] { impl->DoConnect(address); });
}

void LinkClient::Disconnect() {
  asio::post(impl_->io, [impl = impl_.get()] { impl->DoDisconnect(); });
}

bool LinkClient::WaitConnected(std::chrono::milliseconds timeout, std::string* error) {
  Impl& impl = *impl_;
  if (impl.OnIoThread()) {
    if (error) *error = "WaitConnected called on the link's own I/O thread";
    return false;
  }
  std::unique_lock lock(impl.health_mutex);
  if (impl.health_changed.wait_for(lock, timeout, [&] {
        return impl.published.link == LinkState::kConnected;
      }))
    return true;
  if (error) {
    *error = "no answer from " +
             (impl.published.address.empty() ? std::string("the device (not connecting)")
                                              : impl.published.address) +
             " within " + std::to_string(timeout.count()) + " ms";
    if (!impl.published.last_error.empty()) *error += ": " + impl.published.last_error;
  }
  return false;
}

void LinkClient::SetGains(const link::SetGains& gains, CommandCallback done) {
  impl_->Post(MessageType::kSetGains, PayloadOf(gains), std::move(done));
}
void LinkClient::StartEpisode(const link::StartEpisode& start, CommandCallback done) {
  impl_->Post(MessageType::kStartEpisode, PayloadOf(start), std::move(done), start.episode_id);
}
void LinkClient::StopEpisode(std::uint32_t episode_id, CommandCallback done) {
  link::StopEpisode stop;
  stop.episode_id = episode_id;
  impl_->Post(MessageType::kStopEpisode, PayloadOf(stop), std::move(done));
}
void LinkClient::Home(CommandCallback done) {
  impl_->Post(MessageType::kHome, Bytes(), std::move(done));
}
void LinkClient::Enable(CommandCallback done) {
  impl_->Post(MessageType::kEnable, Bytes(), std::move(done));
}
void LinkClient::Disable(CommandCallback done) {
  impl_->Post(MessageType::kDisable, Bytes(), std::move(done));
}
void LinkClient::ClearFault(CommandCallback done) {
  impl_->Post(MessageType::kClearFault, Bytes(), std::move(done));
}
void LinkClient::RequestStatus(CommandCallback done) {
  impl_->Post(MessageType::kStatusRequest, Bytes(), std::move(done));
}

void LinkClient::ResendTelemetry(const link::ResendTelemetry& request) {
  asio::post(impl_->io, [impl = impl_.get(), payload = PayloadOf(request)] {
    if (impl->state == LinkState::kConnected)
      impl->SendFrame(MessageType::kResendTelemetry, impl->session_id, payload);
  });
}

CommandResult LinkClient::SetGainsSync(const link::SetGains& gains) {
  return impl_->RunSync([&](CommandCallback done) { SetGains(gains, std::move(done)); });
}
CommandResult LinkClient::StartEpisodeSync(const link::StartEpisode& start) {
  return impl_->RunSync([&](CommandCallback done) { StartEpisode(start, std::move(done)); });
}
CommandResult LinkClient::StopEpisodeSync(std::uint32_t episode_id) {
  return impl_->RunSync(
      [&](CommandCallback done) { StopEpisode(episode_id, std::move(done)); });
}
CommandResult LinkClient::HomeSync() {
  return impl_->RunSync([&](CommandCallback done) { Home(std::move(done)); });
}
CommandResult LinkClient::EnableSync() {
  return impl_->RunSync([&](CommandCallback done) { Enable(std::move(done)); });
}
CommandResult LinkClient::DisableSync() {
  return impl_->RunSync([&](CommandCallback done) { Disable(std::move(done)); });
}
CommandResult LinkClient::ClearFaultSync() {
  return impl_->RunSync([&](CommandCallback done) { ClearFault(std::move(done)); });
}

void LinkClient::EmergencyStop() {
  const auto requested = Clock::now();
  Impl& impl = *impl_;
  // Shown at once (the GUI's latched indicator), before the I/O thread has even run.
  ++impl.estop_requests_in_flight;
  {
    std::lock_guard lock(impl.health_mutex);
    impl.published.estop_pending = true;
  }
  asio::post(impl.io, [impl = &impl, requested] { impl->StartEmergencyStop(requested); });
}

void LinkClient::OnEmergencyStopAcknowledged(
    std::function<void(std::chrono::steady_clock::time_point requested,
                       std::chrono::steady_clock::time_point acknowledged)>
        handler) {
  std::lock_guard lock(impl_->handler_mutex);
  impl_->estop_handler = std::move(handler);
}

int LinkClient::AddTelemetryHandler(std::function<void(const Telemetry&)> handler) {
  std::lock_guard lock(impl_->handler_mutex);
  const int id = impl_->next_handler_id++;
  impl_->telemetry_handlers.Add(id, std::move(handler));
  return id;
}
int LinkClient::AddEpisodeEndHandler(std::function<void(const EpisodeEnd&)> handler) {
  std::lock_guard lock(impl_->handler_mutex);
  const int id = impl_->next_handler_id++;
  impl_->episode_end_handlers.Add(id, std::move(handler));
  return id;
}
int LinkClient::AddHealthHandler(std::function<void(const LinkHealth&)> handler) {
  std::lock_guard lock(impl_->handler_mutex);
  const int id = impl_->next_handler_id++;
  impl_->health_handlers.Add(id, std::move(handler));
  return id;
}
void LinkClient::RemoveHandler(int id) {
  std::lock_guard lock(impl_->handler_mutex);
  if (!impl_->telemetry_handlers.Remove(id) && !impl_->episode_end_handlers.Remove(id))
    impl_->health_handlers.Remove(id);
}

LinkHealth LinkClient::health() const {
  std::lock_guard lock(impl_->health_mutex);
  return impl_->published;
}

}  // namespace bps::link
