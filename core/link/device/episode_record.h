#pragma once
/// The current episode's telemetry as the device recorded it, kept until the next StartEpisode
/// so that the host can ask for lost samples again (ResendTelemetry). Its storage is allocated
/// once, in the constructor, for the longest episode the device accepts.

#include <cstddef>
#include <cstdint>
#include <memory>

#include "link/protocol/messages.h"

namespace bps::link {

class EpisodeRecord {
 public:
  /// Room for `capacity` samples (>= 1).
  explicit EpisodeRecord(std::uint32_t capacity);

  /// Forgets the last episode and starts recording `episode_id`.
  void Start(std::uint32_t episode_id);
  /// Appends the sample of the next tick, taken at device time `time_us`; false when full.
  bool Append(const TelemetrySample& sample, std::uint64_t time_us);

  std::uint32_t capacity() const { return capacity_; }
  std::uint32_t episode_id() const { return episode_id_; }
  /// Samples recorded: ticks 1 .. size().
  std::uint32_t size() const { return size_; }
  /// True when ticks first .. first + count - 1 are all recorded (count >= 1).
  bool Holds(std::uint32_t first, std::uint32_t count) const;
  /// The sample of 1-based `tick` (1 <= tick <= size()) and its device time.
  const TelemetrySample& sample(std::uint32_t tick) const { return samples_[tick - 1]; }
  std::uint64_t time_us(std::uint32_t tick) const { return times_[tick - 1]; }

 private:
  std::uint32_t capacity_;
  std::unique_ptr<TelemetrySample[]> samples_;
  std::unique_ptr<std::uint64_t[]> times_;
  std::uint32_t episode_id_ = 0;
  std::uint32_t size_ = 0;
};

}  // namespace bps::link
