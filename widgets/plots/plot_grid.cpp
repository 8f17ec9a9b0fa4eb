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
  for (QWidget* plot : plots_) plot->setParent(this);
  Relayout();
}

void PlotGrid::Relayout() {
  for (QWidget* plot : plots_) grid_->removeWidget(plot);
  for (int i = 0; i < plot_count(); ++i) {
    grid_->addWidget(plots_[static_cast<std::size_t>(i)], i / columns_, i % columns_);
  }
  // Every column and row gets the same share of the space, whatever was there before.
  for (int c = 0; c < grid_->columnCount(); ++c) grid_->setColumnStretch(c, c < columns_ ? 1 : 0);
  for (int r = 0; r < grid_->rowCount(); ++r) grid_->setRowStretch(r, 1);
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
