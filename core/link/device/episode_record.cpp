#include "link/device/episode_record.h"

namespace bps::link {

EpisodeRecord::EpisodeRecord(std::uint32_t capacity)
    : capacity_(capacity < 1 ? 1 : capacity),
      samples_(new TelemetrySample[capacity_]),
      times_(new std::uint64_t[capacity_]) {}

void EpisodeRecord::Start(std::uint32_t episode_id) {
  episode_id_ = episode_id;
  size_ = 0;
}

bool EpisodeRecord::Append(const TelemetrySample& sample, std::uint64_t time_us) {
  if (size_ >= capacity_) return false;
  samples_[size_] = sample;
  times_[size_] = time_us;
  ++size_;
  return true;
}

bool EpisodeRecord::Holds(std::uint32_t first, std::uint32_t count) const {
  // In 64 bits: first + count cannot wrap.
  return first >= 1 && count >= 1 &&
         static_cast<std::uint64_t>(first) + count - 1 <= static_cast<std::uint64_t>(size_);
}

}  // namespace bps::link
