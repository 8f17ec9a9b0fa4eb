#include "plots/histogram_plot.h"

#include <algorithm>
#include <cmath>

#include <boost/histogram.hpp>

#include <QAreaSeries>
#include <QChart>
#include <QHBoxLayout>
#include <QLabel>
#include <QLayout>
#include <QLineSeries>
#include <QPen>
#include <QSpinBox>
#include <QValueAxis>

#include "plots/chain_colors.h"
#include "plots/series_decimation.h"

namespace bps::widgets {

HistogramPlot::HistogramPlot(QWidget* parent)
    : ChartPlot(parent),
      outline_(new QLineSeries(this)),
      baseline_(new QLineSeries(this)),
      mean_line_(new QLineSeries(this)),
      bin_spin_(new QSpinBox(this)) {
  area_ = new QAreaSeries(outline_, baseline_);
  area_->setName(tr("samples after burn-in"));
  area_->setColor(QColor(70, 110, 180, 150));
  area_->setBorderColor(QColor(40, 70, 130));
  mean_line_->setName(tr("mean"));
  QPen mean_pen(QColor(200, 40, 40));
  mean_pen.setWidthF(2.0);
  mean_line_->setPen(mean_pen);
  AddSeries(area_);
  AddSeries(mean_line_);
  SetAxisTitles(tr("value"), tr("count"));

  bin_spin_->setRange(1, kMaxBins);
  bin_spin_->setValue(bins_);
  bin_spin_->setToolTip(tr("Number of equal-width bins between the smallest and largest sample"));
  auto* controls = new QHBoxLayout();
  auto* label = new QLabel(tr("Bins:"), this);
  label->setBuddy(bin_spin_);
  controls->addStretch();
  controls->addWidget(label);
  controls->addWidget(bin_spin_);
  static_cast<QBoxLayout*>(layout())->addLayout(controls);
  connect(bin_spin_, &QSpinBox::valueChanged, this, &HistogramPlot::SetBinCount);
}

void HistogramPlot::SetParameter(const QString& name, const QString& unit) {
  SetTitle(name);
  SetAxisTitles(unit.isEmpty() ? name : tr("%1 [%2]").arg(name, unit), tr("count"));
}

void HistogramPlot::SetChains(const std::vector<std::vector<double>>& chains,
                              const std::vector<int>& first_iterations) {
  values_.clear();
  iterations_.clear();
  chain_of_.clear();
  chains_ = std::max(static_cast<int>(chains.size()), 1);
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const int first = c < first_iterations.size() ? first_iterations[c] : 0;
    for (std::size_t i = 0; i < chains[c].size(); ++i) {
      if (!std::isfinite(chains[c][i])) continue;
      values_.push_back(chains[c][i]);
      iterations_.push_back(first + static_cast<int>(i));
      chain_of_.push_back(static_cast<int>(c));
    }
  }
  Rebuild();
}

void HistogramPlot::SetPerChain(bool per_chain) {
  if (per_chain == per_chain_) return;
  per_chain_ = per_chain;
  Rebuild();
}

QLineSeries* HistogramPlot::chain_series(int chain) const {
  if (chain < 0 || chain >= static_cast<int>(chain_lines_.size())) return nullptr;
  return chain_lines_[static_cast<std::size_t>(chain)];
}

std::vector<double> HistogramPlot::chain_bin_counts(int chain) const {
  if (chain < 0 || chain >= chains_ || edges_.size() < 2) return {};
  std::vector<double> counts(static_cast<std::size_t>(bins_), 0.0);
  const double low = edges_.front();
  const double width = (edges_.back() - low) / bins_;
  for (std::size_t i = 0; i < kept_.size(); ++i) {
    if (kept_chain_[i] != chain) continue;
    const int b = std::clamp(static_cast<int>(std::floor((kept_[i] - low) / width)), 0, bins_ - 1);
    counts[static_cast<std::size_t>(b)] += 1.0;
  }
  return counts;
}

void HistogramPlot::SetData(const double* values, int count, int first_iteration) {
  chain_of_.clear();
  chains_ = 1;
  values_.clear();
  iterations_.clear();
  values_.reserve(static_cast<std::size_t>(std::max(count, 0)));
  iterations_.reserve(values_.capacity());
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) continue;
    values_.push_back(values[i]);
    iterations_.push_back(first_iteration + i);
  }
  Rebuild();
}

void HistogramPlot::SetBurnIn(int burn_in_iterations) {
  burn_in_ = std::max(burn_in_iterations, 0);
  Rebuild();
}

void HistogramPlot::SetBinCount(int bins) {
  bins = std::clamp(bins, 1, kMaxBins);
  if (bins == bins_ && !edges_.empty()) return;
  bins_ = bins;
  if (bin_spin_->value() != bins) bin_spin_->setValue(bins);  // re-enters, returns early
  Rebuild();
}

void HistogramPlot::Rebuild() {
  kept_.clear();
  kept_chain_.clear();
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (iterations_[i] < burn_in_) continue;
    kept_.push_back(values_[i]);
    kept_chain_.push_back(i < chain_of_.size() ? chain_of_[i] : 0);
  }
  counts_.assign(static_cast<std::size_t>(bins_), 0.0);
  edges_.assign(static_cast<std::size_t>(bins_) + 1, 0.0);
  double low = 0.0;
  double high = 1.0;
  if (!kept_.empty()) {
    low = *std::min_element(kept_.begin(), kept_.end());
    high = *std::max_element(kept_.begin(), kept_.end());
  }
  // A single value (a chain stuck at one state) gets a bin of its own magnitude around it.
  if (high <= low) {
    const double half = 0.5 * std::max(std::abs(low), 1.0) * 1e-3;
    low -= half;
    high += half;
  }
  namespace bh = boost::histogram;
  auto histogram = bh::make_histogram(bh::axis::regular<>(static_cast<unsigned>(bins_), low, high));
  histogram.fill(kept_);
  // The regular axis is half-open, so the maximum lands in the overflow bin: it belongs to the
  // last bin (the histogram covers the closed range [min, max]). Nothing can underflow.
  for (auto&& cell : bh::indexed(histogram, bh::coverage::all)) {
    const int index = std::clamp(cell.index(0), 0, bins_ - 1);
    counts_[static_cast<std::size_t>(index)] += *cell;
  }
  const auto& axis = histogram.axis(0);
  for (int b = 0; b <= bins_; ++b) edges_[static_cast<std::size_t>(b)] = axis.value(b);

  double sum = 0.0;
  for (double v : kept_) sum += v;
  mean_ = kept_.empty() ? std::nan("") : sum / static_cast<double>(kept_.size());

  // The outline steps over the bins: (edge_b, count_b), (edge_b+1, count_b) for each bin.
  QList<QPointF> outline;
  outline.reserve(2 * bins_);
  double max_count = 0.0;
  for (int b = 0; b < bins_; ++b) {
    const double c = counts_[static_cast<std::size_t>(b)];
    outline.append(QPointF(edges_[b], c));
    outline.append(QPointF(edges_[b + 1], c));
    max_count = std::max(max_count, c);
  }
  outline_->replace(outline);
  baseline_->replace(QList<QPointF>{{edges_.front(), 0.0}, {edges_.back(), 0.0}});
  if (std::isfinite(mean_)) {
    mean_line_->replace(QList<QPointF>{{mean_, 0.0}, {mean_, max_count}});
  } else {
    mean_line_->clear();
  }
  // Per chain: a step line per chain over the same bins instead of the pooled area.
  const bool several = per_chain_ && chains_ > 1;
  area_->setVisible(!several);
  while (static_cast<int>(chain_lines_.size()) < (several ? chains_ : 0)) {
    auto* line = new QLineSeries(this);
    const int c = static_cast<int>(chain_lines_.size());
    QPen pen(ChainColor(c));
    pen.setWidthF(1.5);
    line->setPen(pen);
    line->setName(ChainName(c));
    AddSeries(line);
    chain_lines_.push_back(line);
  }
  while (static_cast<int>(chain_lines_.size()) > (several ? chains_ : 0)) {
    chart()->removeSeries(chain_lines_.back());
    delete chain_lines_.back();
    chain_lines_.pop_back();
  }
  if (several) {
    max_count = 0.0;
    for (int c = 0; c < chains_; ++c) {
      const std::vector<double> counts = chain_bin_counts(c);
      QList<QPointF> steps;
      steps.reserve(2 * bins_ + 2);
      steps.append(QPointF(edges_.front(), 0.0));
      for (int b = 0; b < bins_; ++b) {
        steps.append(QPointF(edges_[b], counts[b]));
        steps.append(QPointF(edges_[b + 1], counts[b]));
        max_count = std::max(max_count, counts[b]);
      }
      steps.append(QPointF(edges_.back(), 0.0));
      chain_lines_[static_cast<std::size_t>(c)]->replace(steps);
    }
    if (std::isfinite(mean_)) {
      mean_line_->replace(QList<QPointF>{{mean_, 0.0}, {mean_, max_count}});
    }
  }
  SetNiceRange(x_axis(), edges_.front(), edges_.back());
  SetNiceRange(y_axis(), 0.0, max_count > 0.0 ? 1.05 * max_count : 1.0);
}

}  // namespace bps::widgets
