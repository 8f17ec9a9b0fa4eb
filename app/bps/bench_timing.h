#pragma once
/// Timing helpers shared by the `bps bench` figures: wall-clock seconds on the steady clock and
/// the best time per call over several timed runs (the least disturbed one on a shared machine).

#include <algorithm>
#include <chrono>
#include <cmath>

namespace bps::cli {

using BenchClock = std::chrono::steady_clock;

inline double SecondsSince(BenchClock::time_point start) {
  return std::chrono::duration<double>(BenchClock::now() - start).count();
}

/// Calls `call` repeatedly for about `seconds`, `repeats` times; the smallest mean time per call.
template <typename Call>
double BestSecondsPerCall(Call&& call, int repeats, double seconds) {
  double best = INFINITY;
  for (int r = 0; r < repeats; ++r) {
    const BenchClock::time_point start = BenchClock::now();
    int calls = 0;
    do {
      call();
      ++calls;
    } while (SecondsSince(start) < seconds);
    best = std::min(best, SecondsSince(start) / calls);
  }
  return best;
}

}  // namespace bps::cli
