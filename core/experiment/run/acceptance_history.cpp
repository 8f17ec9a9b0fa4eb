#include "experiment/run/acceptance_history.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "experiment/run/report_text.h"

namespace bps {

double AcceptanceWindow::rate() const {
  return decided > 0 ? static_cast<double>(accepted) / decided
                     : std::numeric_limits<double>::quiet_NaN();
}

int AcceptanceWindowSize(int iterations) {
  if (iterations <= 0) return 0;
  const int even = (iterations + kAcceptanceWindows - 1) / kAcceptanceWindows;
  return std::max(kMinimumAcceptanceWindow, even);
}

AcceptanceHistory AcceptanceOverTime(const std::vector<ChainSample>& samples, int chain) {
  AcceptanceHistory history;
  history.chain = chain;
  history.iterations = std::max(0, static_cast<int>(samples.size()) - 1);
  history.window = AcceptanceWindowSize(history.iterations);
  for (int first = 1; first <= history.iterations; first += history.window) {
    AcceptanceWindow window;
    window.first = first;
    window.last = std::min(history.iterations, first + history.window - 1);
    for (int i = window.first; i <= window.last; ++i) {
      if (samples[i].aborted) continue;
      ++window.decided;
      window.accepted += samples[i].accepted;
    }
    // After the first quarter: (first - 1) / n >= 1/4, in integers.
    const bool late = 4 * (window.first - 1) >= history.iterations;
    if (late && window.decided > 0 && window.accepted == 0) {
      history.stuck.push_back(static_cast<int>(history.windows.size()));
    }
    history.windows.push_back(window);
  }
  return history;
}

nlohmann::json AcceptanceHistoryJson(const AcceptanceHistory& history) {
  nlohmann::json windows = nlohmann::json::array();
  for (const AcceptanceWindow& window : history.windows) {
    const double rate = window.rate();
    windows.push_back({{"first", window.first},
                       {"last", window.last},
                       {"decided", window.decided},
                       {"accepted", window.accepted},
                       {"rate", std::isnan(rate) ? nlohmann::json(nullptr) : nlohmann::json(rate)}});
  }
  return {{"window_iterations", history.window},
          {"windows", windows},
          {"stuck_windows", history.stuck}};
}

std::string AcceptanceHistoryLine(const AcceptanceHistory& history) {
  using internal::Format;
  // Built piecewise: Format writes at most 511 characters per call.
  std::string line = Format("acceptance over time, chain %d (%d windows of %d iterations):",
                            history.chain, static_cast<int>(history.windows.size()),
                            history.window);
  for (const AcceptanceWindow& window : history.windows) {
    const double rate = window.rate();
    if (std::isnan(rate)) {
      line += " -";
    } else if (rate >= 0.1) {
      line += Format(" %.0f%%", 100.0 * rate);
    } else {
      line += Format(" %.1f%%", 100.0 * rate);
    }
  }
  return line + "\n";
}

std::string StuckChainWarning(const AcceptanceHistory& history) {
  if (history.stuck.empty()) return "";
  const AcceptanceWindow& first = history.windows[history.stuck.front()];
  const int more = static_cast<int>(history.stuck.size()) - 1;
  std::string text = internal::Format(
      "chain %d accepted no proposal in iterations %d-%d", history.chain, first.first, first.last);
  if (more > 0) text += internal::Format(" and in %d more window%s", more, more == 1 ? "" : "s");
  return text +
         " after the first quarter: a stuck chain (typically one overestimated log J_hat "
         "holding it; correlated noise (\"rho\") or more particles, see the estimator noise, "
         "or a smaller proposal help)";
}

}  // namespace bps
