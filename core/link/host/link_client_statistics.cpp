#include "link/host/link_client_statistics.h"

#include <algorithm>

namespace bps::link {

void LinkClientStatistics::FrameIn(Clock::time_point now, std::uint32_t missing_before) {
  in_.push_back(now);
  seen_.emplace_back(now, missing_before);
  seen_missing_ += missing_before;
  Prune(now);
}

void LinkClientStatistics::FrameOut(Clock::time_point now) {
  out_.push_back(now);
  Prune(now);
}

void LinkClientStatistics::RoundTrip(Clock::time_point now, double rtt_ms) {
  rtt_ms_ = rtt_ms;
  rtt_.emplace_back(now, rtt_ms);
  Prune(now);
}

void LinkClientStatistics::Clear() {
  in_.clear();
  out_.clear();
  seen_.clear();
  seen_missing_ = 0;
  rtt_.clear();
  rtt_ms_ = 0.0;
}

void LinkClientStatistics::Prune(Clock::time_point now) {
  // An entry leaves its window when it is exactly the window's length old.
  while (!in_.empty() && now - in_.front() >= kRateWindow) in_.pop_front();
  while (!out_.empty() && now - out_.front() >= kRateWindow) out_.pop_front();
  while (!seen_.empty() && now - seen_.front().first >= kLossWindow) {
    seen_missing_ -= seen_.front().second;
    seen_.pop_front();
  }
  while (!rtt_.empty() && now - rtt_.front().first >= kLossWindow) rtt_.pop_front();
}

double LinkClientStatistics::frames_per_second_in(Clock::time_point now) {
  Prune(now);
  return static_cast<double>(in_.size()) / std::chrono::duration<double>(kRateWindow).count();
}

double LinkClientStatistics::frames_per_second_out(Clock::time_point now) {
  Prune(now);
  return static_cast<double>(out_.size()) / std::chrono::duration<double>(kRateWindow).count();
}

double LinkClientStatistics::loss_percent(Clock::time_point now) {
  Prune(now);
  const double received = static_cast<double>(seen_.size());
  const double missing = static_cast<double>(seen_missing_);
  return received + missing > 0.0 ? 100.0 * missing / (received + missing) : 0.0;
}

double LinkClientStatistics::rtt_ms_max(Clock::time_point now) {
  Prune(now);
  double max = 0.0;
  for (const auto& entry : rtt_) max = std::max(max, entry.second);
  return max;
}

}  // namespace bps::link
