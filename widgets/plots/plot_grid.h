#pragma once
/// A grid of equal plots, one per parameter, `columns` wide (the thesis shows its traces and
/// histograms this way). Base of ParameterTracePanel and ParameterHistogramPanel.

#include <vector>

#include <QWidget>

class QGridLayout;

namespace bps::widgets {

class PlotGrid : public QWidget {
  Q_OBJECT

 public:
  explicit PlotGrid(QWidget* parent = nullptr);

  /// Plots per row, at least 1; the plots are laid out again.
  void SetColumns(int columns);
  int columns() const { return columns_; }
  int plot_count() const { return static_cast<int>(plots_.size()); }
  /// Lays out only the plots with shown[k] true (entries past its end count as shown), in
  /// order, and hides the others (a parameter picker's choice); new plots start shown.
  void SetShown(const std::vector<bool>& shown);
  bool plot_shown(int index) const;
  int shown_count() const;
  /// Each row at least this tall (px, 0 by default), so that in a scroll area many plots
  /// scroll rather than shrink to stamps.
  void SetMinimumRowHeight(int pixels);

 protected:
  /// Replaces the plots by `plots` (the grid takes ownership; the old ones are deleted).
  void SetPlots(std::vector<QWidget*> plots);
  QWidget* plot_widget(int index) const { return plots_.at(static_cast<std::size_t>(index)); }

 private:
  void Relayout();

  QGridLayout* grid_ = nullptr;
  std::vector<QWidget*> plots_;
  std::vector<bool> shown_;
  int columns_ = 2;
  int minimum_row_height_ = 0;
};

/// The columns of a count x dimension row-major array (the panels' SetSamples takes rows; the
/// GUI's run buffer already holds columns and calls SetParameterColumns).
std::vector<std::vector<double>> SplitColumns(const double* samples, int count, int dimension);

}  // namespace bps::widgets
