#pragma once
/// The host's end of the pantograph link: one I/O thread (Boost.Asio) that owns the transport,
/// the handshake, heartbeats, link-loss detection and reconnection, and the command queue.
/// Every public function is thread-safe. None blocks on the link except the Wait* and *Sync
/// functions, which the GUI thread never calls (the workbench uses the asynchronous forms and
/// the handlers; the CLI and DeviceEpisodeSource, on their own threads, may block).
///
/// Link loss: no frame from the device for Options::link_loss_ms, or the port closed. The
/// client then reports kLost and reconnects every reconnect_ms (reopen, new handshake). The
/// device faults on its own watchdog meanwhile; clearing that is the caller's decision.
///
/// Emergency stop: EmergencyStop() sends at once from the I/O thread and re-sends every
/// estop_resend_ms until an Ack of the e-stop reports state kEStopped with kFlagTorqueZero. It
/// never gives up while connected; if the link is down it is sent as soon as it is back.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "link/protocol/messages.h"
#include "link/transport/link_address.h"

namespace bps::link {

enum class LinkState {
  kDisconnected,  ///< not asked to connect, or Disconnect()ed
  kConnecting,    ///< port open, handshake sent
  kConnected,     ///< handshake done, frames arriving
  kLost,          ///< was connected; no frames (or port closed); reconnecting
  kRefused,       ///< the device answered Busy: another host holds it (retried)
};
const char* LinkStateName(LinkState state);

/// A snapshot for display and for `bps hw status`.
struct LinkHealth {
  LinkState link = LinkState::kDisconnected;
  std::string address;          ///< LinkAddress::ToString()
  std::string device_name;
  std::uint32_t session_id = 0;
  DeviceLimits limits;          ///< from the handshake
  std::uint32_t capabilities = 0;
  DeviceState device_state = DeviceState::kIdle;  ///< from the latest heartbeat/ack/telemetry
  FaultCause fault = FaultCause::kNone;
  std::uint16_t flags = 0;
  double frames_per_second_in = 0.0;   ///< over the last second
  double frames_per_second_out = 0.0;
  double loss_percent = 0.0;           ///< device frames missing by sequence, last 5 s
  /// Heartbeat round trip, latest: now minus the host time the device's heartbeat echoes. The
  /// device echoes the last host heartbeat it received, so this is an upper bound, high by up
  /// to one host heartbeat period (20 ms).
  double rtt_ms = 0.0;
  double rtt_ms_max = 0.0;             ///< over the last 5 s
  std::uint64_t crc_errors = 0;        ///< all decoder drops are counted; these are the CRC ones
  std::uint64_t truncated = 0;
  /// Frames dropped for anything else: oversized length, bad version, unknown type, malformed
  /// payload, wrong session id, replayed sequence number.
  std::uint64_t other_drops = 0;
  std::uint64_t garbage_bytes = 0;     ///< bytes skipped between frames (line noise)
  std::uint64_t reconnects = 0;        ///< sessions re-established after a loss
  bool estop_pending = false;          ///< EmergencyStop() called, not yet acknowledged
  std::string last_error;              ///< the latest problem in words, e.g. "link lost: ..."
};

/// The device's answer to a command.
struct CommandResult {
  bool acknowledged = false;  ///< false: no Ack after all retries (or the link went down)
  AckResult result = AckResult::kOk;
  DeviceState state = DeviceState::kIdle;
  std::uint16_t flags = 0;
  std::string error;          ///< when !ok(), why, in words
  bool ok() const { return acknowledged && result == AckResult::kOk; }
};
using CommandCallback = std::function<void(const CommandResult&)>;

class LinkClient {
 public:
  struct Options {
    int heartbeat_ms = 20;  ///< host heartbeat period; at most the device's watchdog / 4
    int link_loss_ms = 300;       ///< device silence that counts as link loss
    int reconnect_ms = 500;
    int command_timeout_ms = 100;  ///< per attempt; commands are resent with the same payload
    int command_attempts = 5;
    int estop_resend_ms = 5;
  };

  LinkClient();
  explicit LinkClient(Options options);
  /// Disconnects and joins the I/O thread.
  ~LinkClient();
  LinkClient(const LinkClient&) = delete;
  LinkClient& operator=(const LinkClient&) = delete;

  /// Opens the transport and starts the handshake, asynchronously; progress in health().
  void Connect(const LinkAddress& address);
  /// Stops reconnecting and closes the port (heartbeats stop, so the device's watchdog will
  /// fault it if its motors were on).
  void Disconnect();
  /// Blocks until kConnected or the timeout; false with *error ("no answer from udp://...").
  bool WaitConnected(std::chrono::milliseconds timeout, std::string* error);

  // Commands. Each is sent on the I/O thread and resent until acknowledged; `done` (optional)
  // runs on the I/O thread with the result.
  void SetGains(const link::SetGains& gains, CommandCallback done = {});
  void StartEpisode(const link::StartEpisode& start, CommandCallback done = {});
  void StopEpisode(std::uint32_t episode_id, CommandCallback done = {});
  void Home(CommandCallback done = {});
  void Enable(CommandCallback done = {});
  void Disable(CommandCallback done = {});
  void ClearFault(CommandCallback done = {});
  void RequestStatus(CommandCallback done = {});
  /// Not acknowledged individually: the device answers with Telemetry frames.
  void ResendTelemetry(const link::ResendTelemetry& request);
  /// The same commands, blocking the calling thread (never the GUI's) until the result.
  CommandResult SetGainsSync(const link::SetGains& gains);
  CommandResult StartEpisodeSync(const link::StartEpisode& start);
  CommandResult StopEpisodeSync(std::uint32_t episode_id);
  CommandResult HomeSync();
  CommandResult EnableSync();
  CommandResult DisableSync();
  CommandResult ClearFaultSync();

  /// Latched e-stop, see the header comment. Never blocks; callable from any thread (the GUI's
  /// shortcut handler calls it directly).
  void EmergencyStop();
  /// Called on the I/O thread when the device has acknowledged the e-stop with torques zero;
  /// `requested` is the steady-clock time EmergencyStop() was called.
  void OnEmergencyStopAcknowledged(
      std::function<void(std::chrono::steady_clock::time_point requested,
                         std::chrono::steady_clock::time_point acknowledged)> handler);

  /// Handlers run on the I/O thread; keep them short (copy and signal). Each Add returns an id
  /// for Remove. Telemetry: every valid telemetry frame of the session; EpisodeEnd: every
  /// episode end; Health: on every change of link or device state. Handlers run under one
  /// lock that RemoveHandler also takes: once RemoveHandler has returned, the handler is not
  /// running and will not be called again, so an object may remove its handler in its
  /// destructor. Hence a handler must never wait for a thread that may be calling Add/Remove
  /// (no Qt::BlockingQueuedConnection to the GUI thread).
  int AddTelemetryHandler(std::function<void(const Telemetry&)> handler);
  int AddEpisodeEndHandler(std::function<void(const EpisodeEnd&)> handler);
  int AddHealthHandler(std::function<void(const LinkHealth&)> handler);
  void RemoveHandler(int id);

  LinkHealth health() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bps::link
