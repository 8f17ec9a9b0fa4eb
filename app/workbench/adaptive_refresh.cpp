#include "adaptive_refresh.h"

#include <algorithm>
#include <cmath>

#include <time.h>

namespace bps::workbench {
namespace {

// A quieter cycle pulls the estimate down by this share: one quick redraw (the tab in view
// changed to a small plot) does not speed the refresh up at once, ten do.
constexpr double kDecay = 0.2;

// CPU time of the calling thread (the GUI thread: OnTimer runs there), ns.
qint64 ThreadCpuNs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<qint64>(now.tv_sec) * 1000000000 + now.tv_nsec;
}

}  // namespace

int AdaptiveRefresh::IntervalFor(double busy_ms, const Options& options) {
  const double wanted = std::max(0.0, busy_ms) / options.busy_budget;
  if (!std::isfinite(wanted) || wanted >= options.max_interval_ms) return options.max_interval_ms;
  return std::clamp(static_cast<int>(std::ceil(wanted)), options.min_interval_ms,
                    options.max_interval_ms);
}

AdaptiveRefresh::AdaptiveRefresh(std::function<void()> refresh, QObject* parent)
    : AdaptiveRefresh(std::move(refresh), Options(), parent) {}

AdaptiveRefresh::AdaptiveRefresh(std::function<void()> refresh, Options options, QObject* parent)
    : QObject(parent),
      refresh_(std::move(refresh)),
      options_(options),
      interval_ms_(options.min_interval_ms) {
  timer_.setSingleShot(true);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &AdaptiveRefresh::OnTimer);
  clock_.start();
}

void AdaptiveRefresh::Start() {
  cycle_start_ns_ = -1;
  timer_.start(interval_ms_);
}

void AdaptiveRefresh::Stop() { timer_.stop(); }

void AdaptiveRefresh::OnTimer() {
  const qint64 now = clock_.nsecsElapsed();
  const qint64 busy = ThreadCpuNs();
  if (cycle_start_ns_ >= 0) {
    const double busy_ms = (busy - busy_at_cycle_start_ns_) * 1e-6;
    busy_estimate_ms_ = busy_ms > busy_estimate_ms_
                            ? busy_ms
                            : (1.0 - kDecay) * busy_estimate_ms_ + kDecay * busy_ms;
    ++measured_;
    busy_total_ms_ += busy_ms;
    busy_max_ms_ = std::max(busy_max_ms_, busy_ms);
    cycle_total_ms_ += (now - cycle_start_ns_) * 1e-6;
  }
  cycle_start_ns_ = now;
  busy_at_cycle_start_ns_ = busy;
  refresh_();
  // The interval runs from this refresh's start; it follows the cycles measured so far, so a
  // redraw that suddenly takes longer costs one busier cycle before the interval follows it.
  interval_ms_ = IntervalFor(busy_estimate_ms_, options_);
  const int spent_ms = static_cast<int>((clock_.nsecsElapsed() - now) / 1000000);
  timer_.start(std::max(0, interval_ms_ - spent_ms));
}

}  // namespace bps::workbench
