#pragma once
/// One panel of a thesis figure (FigureView): a FigurePanel's series drawn on a ChartPlot, in
/// the axes' display units (drawn value = SI value * FigureAxis::display_scale).
///   kLine     a solid line in the series' colour;
///   kBand     a mean line over a translucent area [low, high] in the same colour;
///   kDashed   a dashed dark grey line on top (a reference: the pantograph's circle);
///   kScatter  small round markers, lighter when there are thousands;
///   kBars     translucent bars of bar_width centred at x, several series overlaid.
/// A log axis (FigureAxis::log_scale) is a base-10 QLogValueAxis replacing the value axis,
/// and points with a non-positive (or non-finite) coordinate on it are not drawn. An
/// equal-aspect panel keeps one x unit as long in pixels as one y unit (as PathPlot).
/// Lines whose x never decreases are min/max decimated for the screen (series_decimation.h),
/// others thinned to every k-th point above kMaxPoints; the CSV (WriteFigureCsv) never is.

#include <functional>
#include <string>
#include <vector>

#include "figures/figure_data.h"
#include "plots/chart_plot.h"

class QAbstractAxis;
class QAreaSeries;
class QColor;
class QXYSeries;

namespace bps::widgets {

class FigurePanelPlot : public ChartPlot {
  Q_OBJECT

 public:
  /// `color_of` gives a series name's colour (the same in every panel of a figure). The
  /// panel's title and legend are FigureView's (figure_legend.h): the chart has neither.
  FigurePanelPlot(const bps::FigurePanel& panel,
                  const std::function<QColor(const std::string&)>& color_of,
                  QWidget* parent = nullptr);

  /// The axes as drawn: x_axis() / y_axis(), or the QLogValueAxis that replaced one.
  QAbstractAxis* shown_x_axis() const { return shown_x_; }
  QAbstractAxis* shown_y_axis() const { return shown_y_; }

  /// The series drawn for FigureSeries `name`: the line (kLine, kDashed, kBand's mean), the
  /// QScatterSeries, or for kBars the bars' outline (the area's upper series); nullptr if none.
  QXYSeries* series_named(const QString& name) const;
  /// The area of a kBand or kBars series `name`; nullptr for the other styles or none.
  QAreaSeries* area_named(const QString& name) const;

  /// Columns a line is decimated to at least: an exported panel is drawn at three times its
  /// on-screen width (kPngScale), so the widget's own width would be too coarse.
  static constexpr int kMinimumFigureColumns = 1500;
  /// Lines that go back in x (paths) keep every k-th point above this many.
  static constexpr int kMaxPoints = 20000;
  /// The smallest size a panel is laid out at (px): half its export size.
  static constexpr int kMinimumWidth = 240;
  static constexpr int kMinimumHeight = 160;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  struct Drawn {
    QString name;
    QXYSeries* main = nullptr;
    QAreaSeries* area = nullptr;
  };
  /// Display-unit data extent, widened by each drawn point.
  struct Extent {
    double x_low, x_high, y_low, y_high;
    bool Empty() const { return !(x_low <= x_high && y_low <= y_high); }
  };

  void ReplaceLogAxes(const bps::FigurePanel& panel);
  void AddDrawn(const bps::FigureSeries& series, const QColor& color);
  void Attach(QAbstractSeries* series);
  void SetRanges();
  /// Widens the x or y range about its centre so that a unit is as long on both axes, with
  /// the same round tick step on both (PathPlot's method).
  void ApplyEqualAspect();
  /// Shows every k-th x tick when the plot area is too narrow for all of their labels.
  void FitXTicks();

  double x_scale_ = 1.0, y_scale_ = 1.0;
  bool x_log_ = false, y_log_ = false;
  // FigureAxis::view_low/high of y in display units (NaN: the data's range).
  double y_view_low_ = 0.0, y_view_high_ = 0.0;
  bool y_has_view_ = false;
  bool equal_aspect_ = false;
  bool applying_ = false;  // ApplyEqualAspect is running (it must not re-enter)
  bool fitting_ = false;   // FitXTicks is running
  int x_intervals_ = 0;    // SetNiceRange's x tick intervals, FitXTicks' starting point
  bool has_scatter_ = false;
  bool has_bars_ = false;
  Extent extent_;
  QAbstractAxis* shown_x_ = nullptr;
  QAbstractAxis* shown_y_ = nullptr;
  std::vector<Drawn> drawn_;
};

}  // namespace bps::widgets
