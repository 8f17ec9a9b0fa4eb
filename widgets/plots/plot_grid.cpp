#include "plots/plot_grid.h"

#include <algorithm>

#include <QGridLayout>

namespace bps::widgets {

PlotGrid::PlotGrid(QWidget* parent) : QWidget(parent), grid_(new QGridLayout(this)) {
  grid_->setContentsMargins(0, 0, 0, 0);
}

void PlotGrid::SetColumns(int columns) {
  columns_ = std::max(columns, 1);
  Relayout();
}

void PlotGrid::SetPlots(std::vector<QWidget*> plots) {
  for (QWidget* plot : plots_) {
    grid_->removeWidget(plot);
    delete plot;
  }
  plots_ = std::move(plots);
  shown_.assign(plots_.size(), true);
  for (QWidget* plot : plots_) plot->setParent(this);
  Relayout();
}

void PlotGrid::SetShown(const std::vector<bool>& shown) {
  for (std::size_t k = 0; k < shown_.size(); ++k) shown_[k] = k >= shown.size() || shown[k];
  Relayout();
}

bool PlotGrid::plot_shown(int index) const {
  return index >= 0 && index < plot_count() && shown_[static_cast<std::size_t>(index)];
}

int PlotGrid::shown_count() const {
  return static_cast<int>(std::count(shown_.begin(), shown_.end(), true));
}

void PlotGrid::SetMinimumRowHeight(int pixels) {
  minimum_row_height_ = std::max(pixels, 0);
  Relayout();
}

void PlotGrid::Relayout() {
  for (QWidget* plot : plots_) grid_->removeWidget(plot);
  int cell = 0;
  for (int i = 0; i < plot_count(); ++i) {
    QWidget* plot = plots_[static_cast<std::size_t>(i)];
    if (!shown_[static_cast<std::size_t>(i)]) {
      plot->hide();
      continue;
    }
    grid_->addWidget(plot, cell / columns_, cell % columns_);
    plot->show();
    ++cell;
  }
  // Every column and row in use gets the same share of the space, whatever was there before.
  const int rows = (cell + columns_ - 1) / columns_;
  for (int c = 0; c < grid_->columnCount(); ++c) grid_->setColumnStretch(c, c < columns_ ? 1 : 0);
  for (int r = 0; r < grid_->rowCount(); ++r) {
    grid_->setRowStretch(r, r < rows ? 1 : 0);
    grid_->setRowMinimumHeight(r, r < rows ? minimum_row_height_ : 0);
  }
}

std::vector<std::vector<double>> SplitColumns(const double* samples, int count, int dimension) {
  std::vector<std::vector<double>> columns(static_cast<std::size_t>(std::max(dimension, 0)));
  for (int k = 0; k < dimension; ++k) {
    columns[k].resize(static_cast<std::size_t>(std::max(count, 0)));
    for (int i = 0; i < count; ++i) columns[k][i] = samples[static_cast<std::size_t>(i) * dimension + k];
  }
  return columns;
}

}  // namespace bps::widgets
