#include "realtime_loop.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace bps::emulator {

namespace {

std::uint64_t ToNs(const timespec& t) {
  return static_cast<std::uint64_t>(t.tv_sec) * 1000000000u +
         static_cast<std::uint64_t>(t.tv_nsec);
}

timespec FromNs(std::uint64_t ns) {
  timespec t;
  t.tv_sec = static_cast<time_t>(ns / 1000000000u);
  t.tv_nsec = static_cast<long>(ns % 1000000000u);
  return t;
}

std::uint64_t NowNs() {
  timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return ToNs(now);
}

}  // namespace

void JitterHistogram::Add(std::uint64_t jitter_us) {
  ++bins_[std::min<std::uint64_t>(jitter_us, kBins - 1)];
  max_ = std::max(max_, jitter_us);
  ++count_;
}

std::uint64_t JitterHistogram::Quantile(double q) const {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::uint64_t>(rank, 1)) return i;
  }
  return kBins - 1;
}

void RealtimeLoop::Run(const std::function<bool()>& tick) {
  std::uint64_t deadline = NowNs() + period_ns_;
  std::uint64_t last_wake = 0;
  for (;;) {
    const timespec at = FromNs(deadline);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, nullptr) != 0) {
      // EINTR: a signal; sleep on to the same deadline (tick() sees the stop flag).
    }
    const std::uint64_t wake = NowNs();
    if (last_wake != 0) {
      const std::uint64_t period = wake - last_wake;
      const std::uint64_t deviation =
          period > period_ns_ ? period - period_ns_ : period_ns_ - period;
      jitter_.Add(deviation / 1000u);
    }
    last_wake = wake;
    if (!tick()) return;
    deadline += period_ns_;
    const std::uint64_t now = NowNs();
    if (now > deadline + kMaxLag * period_ns_) {
      deadline = now + period_ns_;
      ++resyncs_;
    }
  }
}

std::string RealtimeLoop::Report() const {
  return "loop period jitter: p50 " + std::to_string(jitter_.Quantile(0.5)) + " us, p99 " +
         std::to_string(jitter_.Quantile(0.99)) + " us, max " + std::to_string(jitter_.max()) +
         " us over " + std::to_string(jitter_.count()) + " ticks";
}

}  // namespace bps::emulator
