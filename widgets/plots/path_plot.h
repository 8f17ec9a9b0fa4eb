#pragma once
/// The pantograph's end-effector path in the plane: the reference (e.g. the 20 mm circle of
/// SPEC.md 3.2) and the actual path of a test run, in millimetres, with equal scales on both
/// axes (a circle looks round whatever the widget's shape).
///
/// Paths are not functions of x, so min/max decimation does not apply; a test run has a few
/// thousand points (n = 5000 at dt = 1 ms), which a line series draws quickly. Longer paths are
/// thinned to kMaxPoints by keeping every k-th point (and the last).

#include <vector>

#include "plots/chart_plot.h"

class QLineSeries;

namespace bps::widgets {

class PathPlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit PathPlot(QWidget* parent = nullptr);

  /// xy arrays hold count points (x0, y0, x1, y1, ...) in metres (the core's SI units); the
  /// plot shows millimetres. Either path may be empty.
  void SetPaths(const double* reference_xy_m, int reference_count, const double* actual_xy_m,
                int actual_count);

  QLineSeries* reference_series() const { return reference_; }
  QLineSeries* actual_series() const { return actual_; }

  static constexpr int kMaxPoints = 20000;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// Widens the x or the y range about its centre so that a millimetre has the same length in
  /// pixels on both axes of the current plot area.
  void ApplyEqualAspect();

  QLineSeries* reference_ = nullptr;
  QLineSeries* actual_ = nullptr;
  bool applying_ = false;  // ApplyEqualAspect is running (it must not re-enter)
  double x_low_ = -1.0, x_high_ = 1.0, y_low_ = -1.0, y_high_ = 1.0;  // data range, mm
};

}  // namespace bps::widgets
