#pragma once
/// A chain's acceptance over time for summary.json and `bps run`'s report (issue 12, point 3):
/// the acceptance rate in consecutive windows of iterations, so that a chain that stops moving
/// part-way (a pseudo-marginal chain held by one lucky, overestimated log J_hat) shows, which
/// the overall rate hides.
///
/// Windowing: iterations 1..n (iteration 0, the initial state, is no decision) in windows of
/// w = max(50, ceil(n / 20)) iterations, the last one possibly shorter: at most 20 windows, and
/// never fewer than 50 iterations in a window but the last (so a rate of a few percent is not
/// read from a handful of proposals). 2,000 iterations: 20 windows of 100; 50,000: 20 of 2,500.
/// A window's rate is accepted / decided, where the aborted iterations (a device episode
/// stopped from outside: no decision, samplers/metropolis_hastings.h) are left out of both;
/// a window with no decision has no rate (NaN, null in JSON).
///
/// Stuck: a window that starts after the first quarter of the iterations (its first iteration
/// - 1 >= n / 4), has decisions and accepted none of them. After the first quarter because the
/// early windows are burn-in (a chain started far out may rightly reject for a while) and the
/// later ones are what the posterior and the point estimate are made of. Zero accepted in 50
/// or more decisions is a fact, not a test: a healthy chain accepting 2% of proposals still
/// has (0.98)^50 = 36% odds of a zero window of 50, so for short, low-acceptance runs the
/// warning means "this chain barely moves", which is then true anyway.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "samplers/metropolis_hastings.h"

namespace bps {

inline constexpr int kAcceptanceWindows = 20;          ///< at most this many windows
inline constexpr int kMinimumAcceptanceWindow = 50;    ///< iterations, except the last window

struct AcceptanceWindow {
  int first = 0;     ///< first iteration of the window (1-based, inclusive)
  int last = 0;      ///< last iteration (inclusive)
  int decided = 0;   ///< iterations not aborted
  int accepted = 0;  ///< accepted proposals
  /// accepted / decided; NaN when decided == 0.
  double rate() const;
};

struct AcceptanceHistory {
  int chain = 0;
  int iterations = 0;  ///< n, the iterations after the initial state
  int window = 0;      ///< w, iterations per window (0 when n == 0)
  std::vector<AcceptanceWindow> windows;
  std::vector<int> stuck;  ///< indices into windows of the stuck ones (see the file comment)
};

/// w = max(kMinimumAcceptanceWindow, ceil(n / kAcceptanceWindows)); 0 for n <= 0.
int AcceptanceWindowSize(int iterations);

/// The windows of `samples` (a chain's samples, iteration 0 first, as MetropolisHastings keeps
/// them; samples[i].iteration == i) and the stuck ones; `chain` labels the result.
AcceptanceHistory AcceptanceOverTime(const std::vector<ChainSample>& samples, int chain);

/// {"window_iterations": w, "windows": [{"first", "last", "decided", "accepted", "rate"}...],
/// "stuck_windows": [indices]} (a NaN rate as null).
nlohmann::json AcceptanceHistoryJson(const AcceptanceHistory& history);

/// "acceptance over time, chain 0 (20 windows of 250 iterations): 31% 24% 9.0% ... 0.0%\n"
/// (one decimal below 10%, "-" for a window without decisions).
std::string AcceptanceHistoryLine(const AcceptanceHistory& history);

/// "" if the chain has no stuck window, else one sentence naming the first stuck window and
/// how many there are, with what to do (no "warning: " prefix and no newline).
std::string StuckChainWarning(const AcceptanceHistory& history);

}  // namespace bps
