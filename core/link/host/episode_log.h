#pragma once
/// The log of every episode a tuning session ran: one entry per episode, whatever its outcome,
/// written out as episodes.csv and kept in the session's checkpoint. The episode source
/// appends (on the session's thread); a view may read a copy from another thread.

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "rollout/episode_source.h"

namespace bps::link {

struct EpisodeLogEntry {
  int iteration = 0;              ///< the sampler's iteration (0: the initial state)
  std::uint32_t episode_id = 0;   ///< the device's episode id, 0 if it never started
  std::vector<double> theta;      ///< the gains the episode ran with
  EpisodeStatus status = EpisodeStatus::kCompleted;
  /// Why it failed or was aborted, in a word: "none", "reward_region", "plant_failure",
  /// "link_lost", "emergency_stop", "watchdog", "workspace", "missing_telemetry", ...
  std::string cause = "none";
  double discounted_return = 0.0;  ///< R; 0 when aborted
  int failed_step = 0;             ///< 1-based failure step, 0 if none
  int samples = 0;                 ///< telemetry samples received (resent ones included)
  int resent_samples = 0;          ///< of those, received after a ResendTelemetry
  double start_time = 0.0;         ///< s since the Unix epoch (system clock)
  double duration = 0.0;           ///< s, wall time from the request to the result
};

const char* EpisodeStatusName(EpisodeStatus status);  ///< "completed", "failed", "aborted"
/// Reads EpisodeStatusName's words; false for anything else.
bool ParseEpisodeStatus(const std::string& text, EpisodeStatus* status);

class EpisodeLog {
 public:
  /// The iteration the next entries belong to (the session sets it before each step).
  void set_iteration(int iteration);
  int iteration() const;
  void Append(EpisodeLogEntry entry);
  std::vector<EpisodeLogEntry> entries() const;
  /// Replaces the entries (a resumed session).
  void Assign(std::vector<EpisodeLogEntry> entries);
  std::size_t size() const;
  /// One more than the largest episode id logged (1 for an empty log): a resumed session
  /// never reuses an id.
  std::uint32_t NextEpisodeId() const;

  /// episodes.csv: iteration,episode_id,theta_1..theta_d,outcome,cause,return,failed_step,
  /// samples,resent_samples,start_time,duration.
  std::string ToCsv(int parameter_dim) const;
  /// The entries as the text of one JSON array (for the checkpoint); FromJson reads it back,
  /// throwing std::invalid_argument naming the bad entry.
  std::string ToJson() const;
  static std::vector<EpisodeLogEntry> FromJson(const std::string& json);

 private:
  mutable std::mutex mutex_;
  int iteration_ = 0;
  std::vector<EpisodeLogEntry> entries_;
};

}  // namespace bps::link
