#include "link_client_hardware_link.h"

#include "link/transport/byte_transport.h"

namespace bps::workbench {

using bps::link::CommandCallback;

LinkClientHardwareLink::LinkClientHardwareLink()
    : client_(std::make_unique<bps::link::LinkClient>()) {}
LinkClientHardwareLink::~LinkClientHardwareLink() = default;

void LinkClientHardwareLink::Connect(const bps::link::LinkAddress& address) {
  client_->Connect(address);
}
void LinkClientHardwareLink::Disconnect() { client_->Disconnect(); }
void LinkClientHardwareLink::Enable(CommandCallback done) { client_->Enable(std::move(done)); }
void LinkClientHardwareLink::Disable(CommandCallback done) { client_->Disable(std::move(done)); }
void LinkClientHardwareLink::Home(CommandCallback done) { client_->Home(std::move(done)); }
void LinkClientHardwareLink::ClearFault(CommandCallback done) {
  client_->ClearFault(std::move(done));
}
void LinkClientHardwareLink::StopEpisode(std::uint32_t episode_id, CommandCallback done) {
  client_->StopEpisode(episode_id, std::move(done));
}
void LinkClientHardwareLink::SetGains(const bps::link::SetGains& gains, CommandCallback done) {
  client_->SetGains(gains, std::move(done));
}
void LinkClientHardwareLink::StartEpisode(const bps::link::StartEpisode& start,
                                          CommandCallback done) {
  client_->StartEpisode(start, std::move(done));
}
void LinkClientHardwareLink::EmergencyStop() { client_->EmergencyStop(); }
void LinkClientHardwareLink::OnEmergencyStopAcknowledged(EStopAckHandler handler) {
  client_->OnEmergencyStopAcknowledged(std::move(handler));
}
int LinkClientHardwareLink::AddTelemetryHandler(
    std::function<void(const bps::link::Telemetry&)> handler) {
  return client_->AddTelemetryHandler(std::move(handler));
}
int LinkClientHardwareLink::AddEpisodeEndHandler(
    std::function<void(const bps::link::EpisodeEnd&)> handler) {
  return client_->AddEpisodeEndHandler(std::move(handler));
}
int LinkClientHardwareLink::AddHealthHandler(
    std::function<void(const bps::link::LinkHealth&)> handler) {
  return client_->AddHealthHandler(std::move(handler));
}
void LinkClientHardwareLink::RemoveHandler(int id) { client_->RemoveHandler(id); }
bps::link::LinkHealth LinkClientHardwareLink::health() const { return client_->health(); }
std::vector<std::string> LinkClientHardwareLink::ListSerialPorts() const {
  return bps::link::ListSerialPorts();
}

}  // namespace bps::workbench
