#pragma once
// LinkClient's private state and the I/O thread's functions (link_client.h is the interface).
// Included only by link_client*.cpp: it brings in Boost.Asio. Everything here runs on the one
// I/O thread but for the members under "Shared with other threads".
//   link_client.cpp             the public face, construction and shutdown, the health copy
//   link_client_connection.cpp  sending, the handshake, heartbeats, link loss, receiving
//   link_client_commands.cpp    the command queue and its resends, the e-stop loop

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "link/host/link_client.h"
#include "link/host/link_client_statistics.h"
#include "link/protocol/frame.h"
#include "link/protocol/payload_codec.h"
#include "link/transport/byte_transport.h"

namespace bps::link {

/// A message's payload bytes.
template <typename T>
std::vector<std::uint8_t> PayloadOf(const T& message) {
  std::uint8_t payload[kMaxPayload];
  const std::size_t size = EncodePayload(message, payload, sizeof payload);
  return std::vector<std::uint8_t>(payload, payload + size);
}

/// Handlers of one kind, keyed by id. Called with the mutex held, so that once RemoveHandler
/// has returned on another thread the handler is neither running nor called again (the
/// session's episode source removes its handler in its destructor). Recursive, so that a
/// handler may add or remove handlers.
template <typename Arg>
class LinkHandlerList {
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

struct LinkClient::Impl {
  using Clock = std::chrono::steady_clock;
  using Bytes = std::vector<std::uint8_t>;

  explicit Impl(Options options_in);

  static Options Sanitized(Options o);
  ~Impl();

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
  boost::asio::io_context io;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work;
  boost::asio::steady_timer tick_timer, estop_timer, command_timer;
  std::thread thread;
  std::atomic<std::thread::id> io_thread_id{};  // set by the thread itself
  const Clock::time_point epoch;                // our heartbeat clock's zero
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
  std::uint64_t last_telemetry_time_us = 0;  // the newest live telemetry's device time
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
  LinkHandlerList<Telemetry> telemetry_handlers;
  LinkHandlerList<EpisodeEnd> episode_end_handlers;
  LinkHandlerList<LinkHealth> health_handlers;
  std::function<void(Clock::time_point, Clock::time_point)> estop_handler;
  std::atomic<int> estop_requests_in_flight{0};  // EmergencyStop() calls not yet taken

  bool OnIoThread() const { return std::this_thread::get_id() == io_thread_id; }

  std::uint64_t NowMicroseconds(Clock::time_point now) const {
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(now - epoch).count());
  }

  // ---- Health -------------------------------------------------------------------------------
  void Publish();

  // ---- Sending ------------------------------------------------------------------------------
  void SendFrame(MessageType type, std::uint32_t session, const Bytes& payload,
                 std::uint32_t* sequence_out = nullptr);
  void SendHello();
  void SendHeartbeat(Clock::time_point now);

  // ---- Connection ---------------------------------------------------------------------------
  void CloseTransport();
  void DoConnect(const LinkAddress& target);
  void DoDisconnect();
  void Attempt(Clock::time_point now);
  void LinkLost(const std::string& reason, bool retry_now);
  void OnClosed(const std::string& reason);
  std::chrono::milliseconds HeartbeatPeriod() const;
  void StartTicking();
  void OnTick(const boost::system::error_code& ec);

  // ---- Receiving ----------------------------------------------------------------------------
  void OnReceive(const std::uint8_t* data, std::size_t size, bool datagram);
  void OnFrame(const Frame& frame);
  void Accept(Clock::time_point now, std::uint32_t missing);
  void SetDevice(DeviceState device_state, FaultCause fault, std::uint16_t flags);
  void OnHelloReply(const Frame& frame, Clock::time_point now);
  void OnError(const Frame& frame, Clock::time_point now);

  // ---- Commands -----------------------------------------------------------------------------
  void Enqueue(Command command);
  void SendAttempt();
  void OnAck(const Ack& ack, Clock::time_point now);
  bool EarlierAttemptDidIt(const Command& command, const Ack& ack) const;
  void CompleteFront(const CommandResult& result);
  void FailCommands(const std::string& why);

  // ---- Posting from other threads ---------------------------------------------------------
  void Post(MessageType type, Bytes payload, CommandCallback done, std::uint32_t episode_id = 0);

  // Runs `start(done)` and waits for `done`. Every command ends within its attempts, at once
  // when the link goes down, or with a broken promise when the client is destroyed; the bound
  // is a safety net for an I/O thread wedged in a handler, and leaves room for commands queued
  // ahead of this one.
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
    const auto bound =
        std::chrono::milliseconds(options.command_attempts * options.command_timeout_ms) +
        std::chrono::seconds(10);
    if (future.wait_for(bound) != std::future_status::ready) {
      result.error =
          "no result from the link client within " + std::to_string(bound.count()) + " ms";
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
  void StartEmergencyStop(Clock::time_point requested);
  void SendEmergencyStop();
  void OnEmergencyStopAck(const Ack& ack, Clock::time_point now);
};

}  // namespace bps::link
