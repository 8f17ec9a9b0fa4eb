#pragma once
/// What DeviceEpisodeSource needs of the link: LinkClient's blocking commands, its telemetry
/// and episode-end handlers and its health, behind an interface so that the source's logic
/// (readiness, homing, resends, aborts) is tested against a scripted device as well as against
/// the emulator. WrapLinkClient adapts the real client.

#include <cstdint>
#include <functional>
#include <memory>

#include "link/host/link_client.h"

namespace bps::link {

class DeviceLink {
 public:
  virtual ~DeviceLink() = default;

  virtual LinkHealth health() const = 0;
  // Blocking commands (LinkClient's *Sync): resent until acknowledged or given up.
  virtual CommandResult Enable() = 0;
  virtual CommandResult ClearFault() = 0;
  virtual CommandResult Home() = 0;
  virtual CommandResult SetGains(const SetGains& gains) = 0;
  virtual CommandResult StartEpisode(const StartEpisode& start) = 0;
  virtual CommandResult StopEpisode(std::uint32_t episode_id) = 0;
  virtual void ResendTelemetry(const ResendTelemetry& request) = 0;
  /// Handlers run on the link's thread (copy and signal); ids for RemoveHandler.
  virtual int AddTelemetryHandler(std::function<void(const Telemetry&)> handler) = 0;
  virtual int AddEpisodeEndHandler(std::function<void(const EpisodeEnd&)> handler) = 0;
  virtual void RemoveHandler(int id) = 0;
};

/// The real link; `client` must outlive the adapter.
std::unique_ptr<DeviceLink> WrapLinkClient(LinkClient& client);

}  // namespace bps::link
