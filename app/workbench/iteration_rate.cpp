#include "iteration_rate.h"

namespace bps::workbench {

namespace {
// The window: long enough to average a few slow iterations, short enough to follow a change.
constexpr std::chrono::milliseconds kWindow(1000);
}  // namespace

void IterationRate::Add(Clock::time_point now, int done) {
  samples_.emplace_back(now, done);
  // Keep one sample older than the window so that the rate always spans about a window.
  while (samples_.size() > 2 && now - samples_[1].first >= kWindow) samples_.pop_front();
}

double IterationRate::per_second() const {
  if (samples_.size() < 2) return 0.0;
  const double seconds =
      std::chrono::duration<double>(samples_.back().first - samples_.front().first).count();
  if (!(seconds > 0.0)) return 0.0;
  return (samples_.back().second - samples_.front().second) / seconds;
}

}  // namespace bps::workbench
