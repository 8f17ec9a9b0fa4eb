#pragma once
/// One chart of a time response's stack (TimeResponsePlot): the signals of one display unit
/// against time. A ChartPlot whose range setters are open to the stack that fits them.

#include "plots/chart_plot.h"

namespace bps::widgets {

class TimeGroupChart : public ChartPlot {
  Q_OBJECT

 public:
  explicit TimeGroupChart(QWidget* parent = nullptr);

  using ChartPlot::AddSeries;
  using ChartPlot::SetNiceRange;
  using ChartPlot::SetPaddedRange;
};

}  // namespace bps::widgets
