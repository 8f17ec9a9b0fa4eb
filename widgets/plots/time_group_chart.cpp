#include "plots/time_group_chart.h"

#include <QChart>
#include <QLegend>

namespace bps::widgets {

TimeGroupChart::TimeGroupChart(QWidget* parent) : ChartPlot(parent) {
  // Stacked charts share the height: a thin legend on top, small margins, a floor below which
  // a chart's axes would leave no room for its data.
  chart()->legend()->setAlignment(Qt::AlignTop);
  chart()->setMargins(QMargins(4, 0, 8, 0));
  setMinimumHeight(130);
}

}  // namespace bps::widgets
