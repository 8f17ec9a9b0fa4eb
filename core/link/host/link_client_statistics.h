#pragma once
/// The link client's sliding-window figures (LinkHealth): frames per second both ways over the
/// last second, the device frames lost by sequence number over the last five seconds, and the
/// heartbeat round trip. Fed and read on the client's I/O thread with its steady-clock times;
/// no clock of its own, so a test drives it with made-up times.

#include <chrono>
#include <cstdint>
#include <deque>
#include <utility>

namespace bps::link {

class LinkClientStatistics {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::seconds kRateWindow{1};
  static constexpr std::chrono::seconds kLossWindow{5};

  /// A valid device frame of the session; `missing_before` = frames the sequence number says
  /// were lost just before it (SequenceTracker::gap() after a kGap, else 0).
  void FrameIn(Clock::time_point now, std::uint32_t missing_before);
  void FrameOut(Clock::time_point now);
  /// A heartbeat round trip, ms.
  void RoundTrip(Clock::time_point now, double rtt_ms);
  /// Forgets everything (a new session).
  void Clear();

  double frames_per_second_in(Clock::time_point now);
  double frames_per_second_out(Clock::time_point now);
  /// 100 * lost / (received + lost) over kLossWindow; 0 with nothing received.
  double loss_percent(Clock::time_point now);
  double rtt_ms() const { return rtt_ms_; }
  /// The largest round trip in kLossWindow, 0 if none.
  double rtt_ms_max(Clock::time_point now);

 private:
  void Prune(Clock::time_point now);

  std::deque<Clock::time_point> in_, out_;                       // kRateWindow
  std::deque<std::pair<Clock::time_point, std::uint32_t>> seen_;  // kLossWindow: missing_before
  std::uint64_t seen_missing_ = 0;                                // sum over seen_
  std::deque<std::pair<Clock::time_point, double>> rtt_;          // kLossWindow
  double rtt_ms_ = 0.0;
};

}  // namespace bps::link
