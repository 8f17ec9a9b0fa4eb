#pragma once
/// HardwareLink over the real link client (core/link/host/link_client.h): owns a LinkClient and
/// forwards to it one to one.

#include <memory>

#include "hardware_link.h"

namespace bps::workbench {

class LinkClientHardwareLink : public HardwareLink {
 public:
  LinkClientHardwareLink();
  ~LinkClientHardwareLink() override;

  void Connect(const bps::link::LinkAddress& address) override;
  void Disconnect() override;
  void Enable(bps::link::CommandCallback done) override;
  void Disable(bps::link::CommandCallback done) override;
  void Home(bps::link::CommandCallback done) override;
  void ClearFault(bps::link::CommandCallback done) override;
  void StopEpisode(std::uint32_t episode_id, bps::link::CommandCallback done) override;
  void SetGains(const bps::link::SetGains& gains, bps::link::CommandCallback done) override;
  void StartEpisode(const bps::link::StartEpisode& start, bps::link::CommandCallback done) override;
  void EmergencyStop() override;
  void OnEmergencyStopAcknowledged(EStopAckHandler handler) override;
  int AddTelemetryHandler(std::function<void(const bps::link::Telemetry&)> handler) override;
  int AddEpisodeEndHandler(std::function<void(const bps::link::EpisodeEnd&)> handler) override;
  int AddHealthHandler(std::function<void(const bps::link::LinkHealth&)> handler) override;
  void RemoveHandler(int id) override;
  bps::link::LinkHealth health() const override;
  std::vector<std::string> ListSerialPorts() const override;

  /// The client itself, for the tuning session's episode source (which blocks on it from the
  /// run's worker thread, never the GUI's).
  bps::link::LinkClient& client() { return *client_; }

 private:
  std::unique_ptr<bps::link::LinkClient> client_;
};

}  // namespace bps::workbench
