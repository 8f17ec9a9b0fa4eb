#pragma once
/// How an MCMC run's proposal adapts (thesis Alg. 8, SPEC.md 6.7): the acceptance rate in a
/// moving window that grows with the run (AdaptationWindow) against the left axis, the target
/// acceptance as a dashed line, and, when the run adapts, the global proposal scale s of each
/// iteration against a logarithmic right axis; a vertical line marks where the fixed-covariance
/// pre-run ends. A plain PMMH run shows the acceptance alone (no scale column). Live data is
/// decimated (min/max per pixel column) and each series replaced once per SetData (STYLE.md,
/// "Live data").

#include <vector>

#include "plots/chart_plot.h"

class QLineSeries;
class QLogValueAxis;

namespace bps::widgets {

/// Proposals in the moving window for a run of `count` proposals: max(100, count / 50), so that
/// a 50,000-iteration run averages 1,000 and its curve is not all noise.
int AdaptationWindow(int count);

class AdaptationPlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit AdaptationPlot(QWidget* parent = nullptr);

  /// accepted[i]: the proposal of iteration first_iteration + i was accepted; scale[i] (may be
  /// nullptr: the run does not adapt) the global proposal scale that iteration used. Pass
  /// proposals only (not PMMH's iteration 0). Non-finite and non-positive scales are not drawn.
  /// The data is read during the call only.
  void SetData(const bool* accepted, const double* scale, int count, int first_iteration);
  /// The last iteration of the fixed pre-run (the line is drawn once the run is past it);
  /// 0 or less: no pre-run to mark.
  void SetPreRunEnd(int iteration);
  /// The acceptance the adaptation aims at, in (0, 1); anything else: no target line.
  void SetTargetAcceptance(double target);

  /// Proposals in the moving window of the last SetData.
  int window() const { return window_; }
  QLineSeries* acceptance_series() const { return acceptance_; }
  QLineSeries* scale_series() const { return scale_; }
  QLineSeries* pre_run_series() const { return pre_run_; }
  QLineSeries* target_series() const { return target_line_; }
  QLogValueAxis* scale_axis() const { return scale_axis_; }

 private:
  void UpdateMarkers();

  QLineSeries* acceptance_ = nullptr;
  QLineSeries* scale_ = nullptr;
  QLineSeries* pre_run_ = nullptr;
  QLineSeries* target_line_ = nullptr;
  QLogValueAxis* scale_axis_ = nullptr;
  int window_ = 100;
  int pre_run_end_ = 0;
  double target_ = -1.0;
  int first_iteration_ = 1;
  int last_iteration_ = 0;  // below first_iteration_ while there is no data
};

}  // namespace bps::widgets
