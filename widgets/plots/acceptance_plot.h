#pragma once
/// The Metropolis-Hastings acceptance rate over the iterations: the cumulative rate (accepted
/// proposals so far / proposals so far) and the rate in a moving window of the last `window`
/// proposals, which shows when a chain gets stuck (a PMMH chain with a lucky J_hat estimate).
/// Both are fractions in [0, 1].

#include <vector>

#include "plots/chart_plot.h"

class QLineSeries;

namespace bps::widgets {

/// rate[i] = (accepted[0] + ... + accepted[i]) / (i + 1).
std::vector<double> CumulativeAcceptance(const bool* accepted, int count);
/// rate[i] = mean of accepted[max(0, i - window + 1) .. i] (a shorter window at the start).
std::vector<double> WindowAcceptance(const bool* accepted, int count, int window);

class AcceptancePlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit AcceptancePlot(QWidget* parent = nullptr);

  /// accepted[i] tells whether the proposal of iteration first_iteration + i was accepted.
  /// Pass the proposals only (iterations 1..K; iteration 0 is the initial state).
  void SetData(const bool* accepted, int count, int first_iteration);
  /// Proposals in the moving window, at least 1; default kDefaultWindow. Applies from the next
  /// SetData.
  void SetWindow(int proposals);
  int window() const { return window_; }

  QLineSeries* cumulative_series() const { return cumulative_; }
  QLineSeries* window_series() const { return windowed_; }

  static constexpr int kDefaultWindow = 100;

 private:
  QLineSeries* cumulative_ = nullptr;
  QLineSeries* windowed_ = nullptr;
  int window_ = kDefaultWindow;
};

}  // namespace bps::widgets
