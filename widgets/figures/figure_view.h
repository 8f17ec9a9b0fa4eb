#pragma once
/// A thesis figure drawn (issue 14): FigureData's panels as a grid of charts under the
/// figure's title, its notes beneath. Every axis is titled with its display unit
/// (FigureAxis::Label) and the values are drawn scaled to it (FigureAxis::display_scale); a
/// log axis draws only positive values; an equal-aspect panel keeps one x unit as long as one
/// y unit. Panels that share a legend (the same series names) show it once, beneath the
/// figure's title (objectName "figure_legend"); else each panel shows its own in its caption
/// above it (objectName "panel_caption", with its title). Legends wrap, never cover data,
/// and a row's captions are as tall as its tallest, so the plot areas of a row line up.

#include <QWidget>

#include "figures/figure_data.h"

class QLabel;
class QGridLayout;

namespace bps::widgets {

class ChartPlot;

class FigureView : public QWidget {
  Q_OBJECT

 public:
  explicit FigureView(QWidget* parent = nullptr);

  /// Replaces whatever was shown.
  void SetFigure(const bps::FigureData& figure);
  const bps::FigureData& figure() const { return figure_; }

  int panel_count() const { return static_cast<int>(panels_.size()); }
  /// Panel i's chart (its chart() holds the series, named as FigureSeries::name).
  ChartPlot* panel(int index) const { return panels_.at(static_cast<std::size_t>(index)); }

  /// The size a figure of `panels` panels in `columns` columns is exported at before the
  /// PNG scale: about 480 x 320 per panel plus the title.
  static QSize ExportSize(int panels, int columns);

 private:
  bps::FigureData figure_;
  QLabel* title_ = nullptr;
  QLabel* legend_ = nullptr;  // the shared legend, hidden when the panels have their own
  QLabel* notes_ = nullptr;
  QGridLayout* grid_ = nullptr;  // row 2r: the captions of panel row r; row 2r + 1: the charts
  std::vector<ChartPlot*> panels_;
  std::vector<QLabel*> captions_;
};

/// Writes `figure` into `directory` (created if missing) as ID.png, ID.svg, ID.pdf (ID =
/// figure.id) and ID.csv (WriteFigureCsv: the numbers drawn, in SI). The PNG is rendered at
/// `png_scale` times ExportSize (kPngScale by default; the README's gallery uses 1).
/// Returns false with a translated message naming the file that could not be written; no
/// partial file is left behind.
bool ExportFigure(const bps::FigureData& figure, const QString& directory, QString* error,
                  double png_scale = -1.0);

}  // namespace bps::widgets
