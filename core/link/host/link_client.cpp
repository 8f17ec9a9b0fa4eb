// The host's end of the link (link_client.h): the public face, which posts to the I/O thread,
// the Impl's construction and shutdown, and the health copy that other threads read.

#include "link/host/link_client.h"

#include <boost/asio/post.hpp>

#include "link/host/link_client_impl.h"

namespace bps::link {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;
using Bytes = std::vector<std::uint8_t>;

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

LinkClient::Impl::Impl(Options options_in)
    : options(Sanitized(options_in)),
      work(asio::make_work_guard(io)),
      tick_timer(io),
      estop_timer(io),
      command_timer(io),
      epoch(Clock::now()),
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
LinkClient::Options LinkClient::Impl::Sanitized(Options o) {
  o.heartbeat_ms = std::max(1, o.heartbeat_ms);
  o.link_loss_ms = std::max(1, o.link_loss_ms);
  o.reconnect_ms = std::max(1, o.reconnect_ms);
  o.command_timeout_ms = std::max(1, o.command_timeout_ms);
  o.command_attempts = std::max(1, o.command_attempts);
  o.estop_resend_ms = std::max(1, o.estop_resend_ms);
  return o;
}

LinkClient::Impl::~Impl() {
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

void LinkClient::Impl::Publish() {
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
  h.other_drops =
      d.oversized + d.bad_version + d.unknown_type + malformed + wrong_session + replayed;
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
  if (impl.health_changed.wait_for(lock, timeout,
                                   [&] { return impl.published.link == LinkState::kConnected; }))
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
  return impl_->RunSync([&](CommandCallback done) { StopEpisode(episode_id, std::move(done)); });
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
