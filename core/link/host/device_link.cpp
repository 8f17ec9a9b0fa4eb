#include "link/host/device_link.h"

#include <utility>

namespace bps::link {

namespace {

class LinkClientAdapter final : public DeviceLink {
 public:
  explicit LinkClientAdapter(LinkClient& client) : client_(client) {}

  LinkHealth health() const override { return client_.health(); }
  CommandResult Enable() override { return client_.EnableSync(); }
  CommandResult ClearFault() override { return client_.ClearFaultSync(); }
  CommandResult Home() override { return client_.HomeSync(); }
  CommandResult SetGains(const link::SetGains& gains) override {
    return client_.SetGainsSync(gains);
  }
  CommandResult StartEpisode(const link::StartEpisode& start) override {
    return client_.StartEpisodeSync(start);
  }
  CommandResult StopEpisode(std::uint32_t episode_id) override {
    return client_.StopEpisodeSync(episode_id);
  }
  void ResendTelemetry(const link::ResendTelemetry& request) override {
    client_.ResendTelemetry(request);
  }
  int AddTelemetryHandler(std::function<void(const Telemetry&)> handler) override {
    return client_.AddTelemetryHandler(std::move(handler));
  }
  int AddEpisodeEndHandler(std::function<void(const EpisodeEnd&)> handler) override {
    return client_.AddEpisodeEndHandler(std::move(handler));
  }
  void RemoveHandler(int id) override { client_.RemoveHandler(id); }

 private:
  LinkClient& client_;
};

}  // namespace

std::unique_ptr<DeviceLink> WrapLinkClient(LinkClient& client) {
  return std::make_unique<LinkClientAdapter>(client);
}

}  // namespace bps::link
