#pragma once
/// A thesis figure as data (issue 14): panels of series, each axis named with its unit, values
/// in SI. Qt-free: the core builds it from runs (figure_run.h), the widgets draw it
/// (widgets/figures/figure_view.h) and write it (PNG, SVG, PDF), and WriteFigureCsv writes the
/// very numbers drawn, so that the picture and its CSV cannot disagree.

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace bps {

/// One axis: what it shows, its SI unit (the CSV's) and how it is displayed.
struct FigureAxis {
  std::string quantity;      ///< "rollouts", "k_phi", "e_x", "return R"
  std::string unit;          ///< SI, as stored in the CSV: "m", "N/rad", "" for a number
  std::string display_unit;  ///< as drawn: "mm"; equal to unit when no conversion
  double display_scale = 1.0;  ///< drawn value = stored value * display_scale
  bool log_scale = false;    ///< a log axis (thesis Fig. 5.34); only positive values are drawn
  /// When both are finite, the range drawn (stored unit): a series far outside it (a
  /// diverging curve that would flatten the others) runs off the axis, and the figure's notes
  /// say so. NaN: the range of the data.
  double view_low = std::numeric_limits<double>::quiet_NaN();
  double view_high = std::numeric_limits<double>::quiet_NaN();
  bool has_view() const { return std::isfinite(view_low) && std::isfinite(view_high); }
  /// "quantity [display_unit]", or the bare quantity when it has no unit.
  std::string Label() const;
};

enum class SeriesStyle {
  kLine,     ///< a polyline through (x, y)
  kBand,     ///< a line through (x, y) over the shaded band [low, high] (mean +- sd)
  kDashed,   ///< a dashed polyline (a reference: the pantograph's circle)
  kScatter,  ///< points (x, y) (posterior samples)
  kBars,     ///< a histogram: bars of height y centred at x, all of width bar_width
};

struct FigureSeries {
  std::string name;  ///< the legend: a preset, an algorithm, a signal
  SeriesStyle style = SeriesStyle::kLine;
  std::vector<double> x;     ///< SI (the panel's x axis unit)
  std::vector<double> y;     ///< SI (the panel's y axis unit); same length as x
  std::vector<double> low;   ///< kBand only: same length as x, else empty
  std::vector<double> high;  ///< kBand only
  double bar_width = 0.0;    ///< kBars only, in x's unit
};

struct FigurePanel {
  std::string title;  ///< e.g. the algorithm of a column of trace panels, or ""
  FigureAxis x;
  FigureAxis y;
  /// One unit on x is as long as one on y (a path against its circle, Fig. 5.28).
  bool equal_aspect = false;
  std::vector<FigureSeries> series;
};

struct FigureData {
  std::string id;       ///< the catalogue's id, a file stem: "fig-5.8"
  std::string numbers;  ///< the thesis figure(s) it stands for: "5.8", "5.26-5.27"
  std::string title;    ///< the thesis' caption, shortened
  int columns = 1;      ///< panels are laid out row by row in this many columns
  std::vector<FigurePanel> panels;
  /// Where this figure differs from the thesis' (e.g. "2 runs, not 5"), shown beneath it.
  std::vector<std::string> notes;
};

/// The figure's numbers as one CSV table, one row per point, every series of every panel:
///   panel,panel_title,series,style,x_quantity,x_unit,x,y_quantity,y_unit,y,low,high
/// panel is 1-based; x and y in SI (the axis' unit); low and high are empty unless the style
/// is band; bars give their centre and count. Numbers as CsvWriter writes them (%.17g), so
/// that a reader gets the same doubles back; text fields quoted when they hold a comma or a
/// quote. `file` is the caller's (AtomicOutputFile, or a QSaveFile's handle).
void WriteFigureCsv(std::FILE* file, const FigureData& figure);

/// The style's CSV name: "line", "band", "dashed", "scatter", "bars".
const char* SeriesStyleName(SeriesStyle style);

}  // namespace bps
