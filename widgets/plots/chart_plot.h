#pragma once
/// The common shell of every plot in widgets/plots: a QWidget holding one QChartView whose
/// chart has a bottom and a left QValueAxis. Subclasses add series and fill them with
/// QXYSeries::replace() (STYLE.md, "Live data"), decimated to about two points per pixel
/// column of the plot area. ExportChart (widgets/export/plot_export.h) saves any of them.

#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>

class QAbstractSeries;
class QChart;
class QChartView;
class QValueAxis;
class QXYSeries;

namespace bps::widgets {

class ChartPlot : public QWidget {
  Q_OBJECT

 public:
  explicit ChartPlot(QWidget* parent = nullptr);

  QChart* chart() const { return chart_; }
  QChartView* chart_view() const { return view_; }
  QValueAxis* x_axis() const { return x_axis_; }
  QValueAxis* y_axis() const { return y_axis_; }

  /// Axis titles as shown; the caller includes the unit, e.g. "iteration", "k_phi [N/rad]".
  void SetAxisTitles(const QString& x_title, const QString& y_title);
  /// The chart's title (e.g. the parameter's name).
  void SetTitle(const QString& title);

  /// Pixel columns a series is decimated to: the plot area's width, or the widget's width
  /// before the first layout, never below kMinimumColumns (a tiny plot still shows a shape).
  int DecimationColumns() const;

  static constexpr int kMinimumColumns = 64;

  /// Asks for a file name and saves the plot there (PNG, SVG or PDF by the extension); the
  /// plot's context menu offers it.
  void ExportWithDialog();

 protected:
  /// Adds `series` to the chart and attaches it to both value axes.
  void AddSeries(QAbstractSeries* series);
  /// Sets an axis range [low, high] padded by 5 % on each side, and a unit range around a
  /// degenerate one (a constant trace must not collapse the axis).
  static void SetPaddedRange(QValueAxis* axis, double low, double high);
  /// Sets [low, high] widened to round tick values (about five ticks of 1, 2 or 5 x 10^k).
  static void SetNiceRange(QValueAxis* axis, double low, double high);

 private:
  QChart* chart_ = nullptr;
  QChartView* view_ = nullptr;
  QValueAxis* x_axis_ = nullptr;
  QValueAxis* y_axis_ = nullptr;
};

/// Copies decimated points into the QList that QXYSeries::replace() takes.
QList<QPointF> ToPointList(const std::vector<QPointF>& points);

}  // namespace bps::widgets
