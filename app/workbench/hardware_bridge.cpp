#include "hardware_bridge.h"

namespace bps::workbench {

HardwareBridge::HardwareBridge(HardwareLink& link) : link_(link) {
  std::shared_ptr<Shared> shared = shared_;
  handler_ids_.push_back(link_.AddTelemetryHandler([shared](const bps::link::Telemetry& frame) {
    std::lock_guard<std::mutex> lock(shared->mutex);
    std::vector<bps::link::Telemetry>& frames = shared->pending.telemetry;
    if (frames.size() >= kMaxTelemetryFrames) {
      frames.erase(frames.begin());
      ++shared->pending.telemetry_dropped;
    }
    frames.push_back(frame);
  }));
  handler_ids_.push_back(link_.AddEpisodeEndHandler([shared](const bps::link::EpisodeEnd& end) {
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->pending.episode_ends.push_back(end);
  }));
  handler_ids_.push_back(link_.AddHealthHandler([shared](const bps::link::LinkHealth& health) {
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->pending.health = health;
  }));
  link_.OnEmergencyStopAcknowledged([shared](std::chrono::steady_clock::time_point requested,
                                             std::chrono::steady_clock::time_point acknowledged) {
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->pending.estop_acks.push_back({requested, acknowledged});
    shared->all_acks.push_back({requested, acknowledged});
  });
}

HardwareBridge::~HardwareBridge() {
  for (int id : handler_ids_) link_.RemoveHandler(id);
  link_.OnEmergencyStopAcknowledged({});
}

HardwareBridge::Batch HardwareBridge::Take() {
  Batch taken;
  std::lock_guard<std::mutex> lock(shared_->mutex);
  std::swap(taken, shared_->pending);
  return taken;
}

bps::link::CommandCallback HardwareBridge::Recorder(const QString& command) {
  return [shared = shared_, command](const bps::link::CommandResult& result) {
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->pending.commands.push_back({command, result});
  };
}

std::vector<EStopAck> HardwareBridge::estop_acks() const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->all_acks;
}

}  // namespace bps::workbench
