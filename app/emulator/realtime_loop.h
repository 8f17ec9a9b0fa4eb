#pragma once
/// The 1 kHz loop on a steady clock: clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) to each
/// deadline, deadline += period. It measures the period between successive wake-ups; the
/// jitter is |period - nominal|, kept in a 1 us histogram (fixed memory however long it runs).
/// Falling more than kMaxLag periods behind (the process was descheduled) resynchronises to
/// now instead of running the missed ticks back to back; such resyncs are counted.

#include <array>
#include <cstdint>
#include <functional>
#include <string>

namespace bps::emulator {

class JitterHistogram {
 public:
  void Add(std::uint64_t jitter_us);
  /// The q-quantile (0..1), microseconds; values past the last bin count as the last bin.
  std::uint64_t Quantile(double q) const;
  std::uint64_t max() const { return max_; }
  std::uint64_t count() const { return count_; }

 private:
  static constexpr std::size_t kBins = 100000;  // 0 .. 99.999 ms
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t max_ = 0, count_ = 0;
};

class RealtimeLoop {
 public:
  static constexpr int kMaxLag = 10;
  explicit RealtimeLoop(std::uint64_t period_ns) : period_ns_(period_ns) {}
  /// Calls `tick` once per period until it returns false.
  void Run(const std::function<bool()>& tick);
  const JitterHistogram& jitter() const { return jitter_; }
  std::uint64_t resyncs() const { return resyncs_; }
  /// "loop period jitter: p50 X us, p99 Y us, max Z us over N ticks".
  std::string Report() const;

 private:
  std::uint64_t period_ns_;
  JitterHistogram jitter_;
  std::uint64_t resyncs_ = 0;
};

}  // namespace bps::emulator
