#pragma once
/// What the workbench needs of the pantograph link: the subset of bps::link::LinkClient the
/// Hardware dock and the e-stop use, as an interface, so that the GUI tests drive the dock with
/// a scripted link (tests/app/workbench) and the application with the real client
/// (link_client_hardware_link.h). The contract is LinkClient's (core/link/host/link_client.h):
/// every function is thread-safe and none blocks; handlers and callbacks run on the link's own
/// thread, never the GUI's.

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "link/host/link_client.h"

namespace bps::workbench {

class HardwareLink {
 public:
  using EStopAckHandler = std::function<void(std::chrono::steady_clock::time_point requested,
                                             std::chrono::steady_clock::time_point acknowledged)>;

  virtual ~HardwareLink() = default;

  virtual void Connect(const bps::link::LinkAddress& address) = 0;
  virtual void Disconnect() = 0;
  virtual void Enable(bps::link::CommandCallback done) = 0;
  virtual void Disable(bps::link::CommandCallback done) = 0;
  virtual void Home(bps::link::CommandCallback done) = 0;
  virtual void ClearFault(bps::link::CommandCallback done) = 0;
  virtual void StopEpisode(std::uint32_t episode_id, bps::link::CommandCallback done) = 0;
  virtual void SetGains(const bps::link::SetGains& gains, bps::link::CommandCallback done) = 0;
  virtual void StartEpisode(const bps::link::StartEpisode& start,
                            bps::link::CommandCallback done) = 0;
  /// Never blocks; called straight from the shortcut's key handler.
  virtual void EmergencyStop() = 0;
  virtual void OnEmergencyStopAcknowledged(EStopAckHandler handler) = 0;

  virtual int AddTelemetryHandler(std::function<void(const bps::link::Telemetry&)> handler) = 0;
  virtual int AddEpisodeEndHandler(std::function<void(const bps::link::EpisodeEnd&)> handler) = 0;
  virtual int AddHealthHandler(std::function<void(const bps::link::LinkHealth&)> handler) = 0;
  virtual void RemoveHandler(int id) = 0;
  virtual bps::link::LinkHealth health() const = 0;

  /// Serial ports on this machine, for the port list (bps::link::ListSerialPorts).
  virtual std::vector<std::string> ListSerialPorts() const = 0;
};

}  // namespace bps::workbench
