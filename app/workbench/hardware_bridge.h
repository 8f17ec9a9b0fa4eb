#pragma once
/// Hands what the link's I/O thread receives to the GUI thread without ever making either wait
/// for the other: the link's handlers (HardwareLink) copy into this mutex-guarded buffer and
/// return; the GUI takes the whole batch on its own timer (Take). The lock is held only to
/// append or swap vectors, never while the GUI draws or the link sends.
///
/// Telemetry is bounded (kMaxTelemetryFrames, 20 s at 100 frames/s): if the GUI thread stalls,
/// the oldest frames are dropped from the display, never from the episode (the tuning session
/// records episodes through its own source, not through this buffer).

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <QString>

#include "hardware_link.h"

namespace bps::workbench {

/// One acknowledged e-stop: steady-clock times of the request and of the device's ack.
struct EStopAck {
  std::chrono::steady_clock::time_point requested;
  std::chrono::steady_clock::time_point acknowledged;
  double latency_ms() const {
    return std::chrono::duration<double, std::milli>(acknowledged - requested).count();
  }
};

/// A command's answer, named for the operator ("Home", "Clear fault").
struct CommandNote {
  QString command;
  bps::link::CommandResult result;
};

class HardwareBridge {
 public:
  static constexpr std::size_t kMaxTelemetryFrames = 2000;

  struct Batch {
    std::vector<bps::link::Telemetry> telemetry;
    std::vector<bps::link::EpisodeEnd> episode_ends;
    std::vector<CommandNote> commands;
    std::vector<EStopAck> estop_acks;
    std::optional<bps::link::LinkHealth> health;  ///< the latest, if it changed
    std::size_t telemetry_dropped = 0;            ///< frames dropped for the bound
  };

  /// Registers the handlers with `link` (which must outlive this bridge).
  explicit HardwareBridge(HardwareLink& link);
  /// Removes the handlers.
  ~HardwareBridge();
  HardwareBridge(const HardwareBridge&) = delete;
  HardwareBridge& operator=(const HardwareBridge&) = delete;

  /// Everything since the last Take (GUI thread).
  Batch Take();
  /// A callback for a command that records its answer under `command` (any thread).
  bps::link::CommandCallback Recorder(const QString& command);
  /// Every e-stop acknowledged so far, in order (for the e-stop benchmark; any thread).
  std::vector<EStopAck> estop_acks() const;

  HardwareLink& link() { return link_; }

 private:
  // Shared with the handlers and callbacks, so that a command's answer arriving after the
  // bridge is gone writes into memory that still exists.
  struct Shared {
    std::mutex mutex;
    Batch pending;
    std::vector<EStopAck> all_acks;
  };
  HardwareLink& link_;
  std::vector<int> handler_ids_;
  std::shared_ptr<Shared> shared_ = std::make_shared<Shared>();
};

}  // namespace bps::workbench
