#pragma once
/// One chart of a time response's stack (TimeResponsePlot): the signals of one display unit
/// against time. A ChartPlot whose range setters are open to the stack that fits them, which
/// draws a posterior band and reports what the stack needs to line its plot areas up.

#include <vector>

#include <QColor>
#include <QString>

#include "plots/chart_plot.h"

class QAreaSeries;
class QLineSeries;

namespace bps::widgets {

class TimeGroupChart : public ChartPlot {
  Q_OBJECT

 public:
  explicit TimeGroupChart(QWidget* parent = nullptr);

  using ChartPlot::AddSeries;
  using ChartPlot::SetNiceRange;
  using ChartPlot::SetPaddedRange;

  /// A band drawn under the lines: [low, high] shaded in `colour`, the median dotted.
  struct Band {
    QAreaSeries* area = nullptr;
    QLineSeries* median = nullptr;
    double low = 0.0;  ///< finite range of low and high (NaN when none is finite)
    double high = 0.0;
  };
  /// Adds the band of one signal: time[i] (s), median, low and high per step (display unit),
  /// named "`name`: 90% band" and "`name`: median", neither in the legend. Steps where low or
  /// high is not finite are left out of the area.
  Band AddBand(const std::vector<double>& time, const std::vector<double>& median,
               const std::vector<double>& low, const std::vector<double>& high,
               const QColor& colour, const QString& name);

  /// The widest tick label of the y axis as drawn (px): the stack pads each chart's left
  /// margin by how much narrower its labels are than the widest, so that the plot areas of
  /// the stack start at the same x.
  int TickLabelWidth() const;
  void SetLeftPadding(int pixels);
};

}  // namespace bps::widgets
