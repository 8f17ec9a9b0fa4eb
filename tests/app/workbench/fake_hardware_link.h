#pragma once
// A scripted HardwareLink for the GUI tests: counts the commands it is given and lets the test
// play the I/O thread (health, telemetry, episode ends, e-stop acks) from any thread.

#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "hardware_link.h"

namespace bps::workbench::testing {

class FakeHardwareLink : public HardwareLink {
 public:
  std::atomic<int> connects{0}, disconnects{0}, enables{0}, disables{0}, homes{0},
      clear_faults{0}, stops{0}, estops{0}, set_gains{0}, start_episodes{0};
  bps::link::LinkAddress last_address;
  std::vector<std::string> ports = {"/dev/ttyUSB0", "/dev/ttyACM0"};

  void Connect(const bps::link::LinkAddress& address) override {
    ++connects;
    last_address = address;
  }
  void Disconnect() override { ++disconnects; }
  void Enable(bps::link::CommandCallback) override { ++enables; }
  void Disable(bps::link::CommandCallback) override { ++disables; }
  void Home(bps::link::CommandCallback done) override {
    ++homes;
    std::lock_guard<std::mutex> lock(mutex_);
    last_callback_ = std::move(done);
  }
  void ClearFault(bps::link::CommandCallback) override { ++clear_faults; }
  void StopEpisode(std::uint32_t, bps::link::CommandCallback) override { ++stops; }
  void SetGains(const bps::link::SetGains&, bps::link::CommandCallback) override { ++set_gains; }
  void StartEpisode(const bps::link::StartEpisode&, bps::link::CommandCallback) override {
    ++start_episodes;
  }
  void EmergencyStop() override { ++estops; }
  void OnEmergencyStopAcknowledged(EStopAckHandler handler) override {
    std::lock_guard<std::mutex> lock(mutex_);
    estop_ack_ = std::move(handler);
  }
  int AddTelemetryHandler(std::function<void(const bps::link::Telemetry&)> handler) override {
    std::lock_guard<std::mutex> lock(mutex_);
    telemetry_[++next_id_] = std::move(handler);
    return next_id_;
  }
  int AddEpisodeEndHandler(std::function<void(const bps::link::EpisodeEnd&)> handler) override {
    std::lock_guard<std::mutex> lock(mutex_);
    ends_[++next_id_] = std::move(handler);
    return next_id_;
  }
  int AddHealthHandler(std::function<void(const bps::link::LinkHealth&)> handler) override {
    std::lock_guard<std::mutex> lock(mutex_);
    health_handlers_[++next_id_] = std::move(handler);
    return next_id_;
  }
  void RemoveHandler(int id) override {
    std::lock_guard<std::mutex> lock(mutex_);
    telemetry_.erase(id);
    ends_.erase(id);
    health_handlers_.erase(id);
  }
  bps::link::LinkHealth health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return health_;
  }
  std::vector<std::string> ListSerialPorts() const override { return ports; }

  // The I/O thread's side.
  void PushHealth(const bps::link::LinkHealth& health) {
    std::lock_guard<std::mutex> lock(mutex_);
    health_ = health;
    for (auto& [id, handler] : health_handlers_) handler(health);
  }
  void PushTelemetry(const bps::link::Telemetry& frame) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [id, handler] : telemetry_) handler(frame);
  }
  void PushEpisodeEnd(const bps::link::EpisodeEnd& end) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [id, handler] : ends_) handler(end);
  }
  void AcknowledgeEStop(std::chrono::steady_clock::time_point requested,
                        std::chrono::steady_clock::time_point acknowledged) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (estop_ack_) estop_ack_(requested, acknowledged);
  }
  void AnswerHome(const bps::link::CommandResult& result) {
    bps::link::CommandCallback callback;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      callback = std::move(last_callback_);
    }
    if (callback) callback(result);
  }
  std::size_t handler_count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return telemetry_.size() + ends_.size() + health_handlers_.size();
  }

 private:
  mutable std::mutex mutex_;
  int next_id_ = 0;
  std::map<int, std::function<void(const bps::link::Telemetry&)>> telemetry_;
  std::map<int, std::function<void(const bps::link::EpisodeEnd&)>> ends_;
  std::map<int, std::function<void(const bps::link::LinkHealth&)>> health_handlers_;
  EStopAckHandler estop_ack_;
  bps::link::CommandCallback last_callback_;
  bps::link::LinkHealth health_;
};

}  // namespace bps::workbench::testing
