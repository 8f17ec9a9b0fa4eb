#pragma once
/// Iterations per second over the last second or so of running time, for the progress line:
/// recent enough to follow a throttle change, smooth enough to read.

#include <chrono>
#include <deque>
#include <utility>

namespace bps::workbench {

class IterationRate {
 public:
  using Clock = std::chrono::steady_clock;

  /// Forgets the window (after a pause, whose idle time must not count).
  void Restart() { samples_.clear(); }
  /// Notes that `done` iterations were complete at `now` (non-decreasing).
  void Add(Clock::time_point now, int done);
  /// Iterations per second over the window; 0 until two samples span some time.
  double per_second() const;

 private:
  std::deque<std::pair<Clock::time_point, int>> samples_;
};

}  // namespace bps::workbench
