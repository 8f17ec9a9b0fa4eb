// LinkClient's I/O thread: the command queue, its resends and Acks, and the e-stop resend
// loop (link_client_impl.h).

#include <boost/asio/post.hpp>

#include "link/host/link_client_impl.h"

namespace bps::link {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;
using Bytes = std::vector<std::uint8_t>;

void LinkClient::Impl::Enqueue(Command command) {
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

void LinkClient::Impl::SendAttempt() {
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

void LinkClient::Impl::OnAck(const Ack& ack, Clock::time_point now) {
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
    result.error = std::string(MessageTypeName(command.type)) +
                   " refused: " + AckResultName(ack.result) + " (device " +
                   DeviceStateName(ack.state) + ")";
  CompleteFront(result);
}

// A resent command refused for the state is, when the state is the one the command leads
// to, a command whose first Ack was lost: an earlier attempt was carried out (this host is
// the only one that commands the device, and the device reaches these states from the
// command's start state by that command only).
bool LinkClient::Impl::EarlierAttemptDidIt(const Command& command, const Ack& ack) const {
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

void LinkClient::Impl::CompleteFront(const CommandResult& result) {
  ++command_generation;
  command_timer.cancel();
  CommandCallback done = std::move(commands.front().done);
  commands.pop_front();
  if (done) done(result);
  if (!commands.empty() && commands.front().attempts == 0) SendAttempt();
}

void LinkClient::Impl::FailCommands(const std::string& why) {
  ++command_generation;
  command_timer.cancel();
  std::deque<Command> failed;
  failed.swap(commands);
  CommandResult result;
  result.error = why;
  for (Command& command : failed)
    if (command.done) command.done(result);
}

void LinkClient::Impl::Post(MessageType type, Bytes payload, CommandCallback done,
                            std::uint32_t episode_id) {
  Command command;
  command.type = type;
  command.payload = std::move(payload);
  command.done = std::move(done);
  command.episode_id = episode_id;
  asio::post(io, [this, command = std::move(command)]() mutable { Enqueue(std::move(command)); });
}

void LinkClient::Impl::StartEmergencyStop(Clock::time_point requested) {
  if (!estop_active) {
    estop_active = true;
    estop_requested = requested;
  }
  --estop_requests_in_flight;
  SendEmergencyStop();
  Publish();
}

void LinkClient::Impl::SendEmergencyStop() {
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

void LinkClient::Impl::OnEmergencyStopAck(const Ack& ack, Clock::time_point now) {
  if (!estop_active || ack.state != DeviceState::kEStopped || (ack.flags & kFlagTorqueZero) == 0)
    return;  // keep re-sending until the device says it is stopped with torques zero
  estop_active = false;
  estop_timer.cancel();
  {
    // The handler runs before health() stops saying "pending": whoever sees the e-stop
    // acknowledged there also finds the handler's work done.
    // Under the handler lock like the others; a copy, so that it may replace itself.
    std::lock_guard lock(handler_mutex);
    const auto handler = estop_handler;
    if (handler) handler(estop_requested, now);
  }
  Publish();
}

}  // namespace bps::link
