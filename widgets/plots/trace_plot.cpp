#include "plots/trace_plot.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <QAreaSeries>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include "plots/chain_colors.h"
#include "plots/series_decimation.h"

namespace bps::widgets {

TracePlot::TracePlot(QWidget* parent)
    : ChartPlot(parent),
      trace_(new QLineSeries(this)),
      running_mean_(new QLineSeries(this)),
      burn_in_upper_(new QLineSeries(this)),
      burn_in_lower_(new QLineSeries(this)) {
  burn_in_area_ = new QAreaSeries(burn_in_upper_, burn_in_lower_);
  burn_in_area_->setName(tr("burn-in"));
  burn_in_area_->setColor(QColor(128, 128, 128, 60));
  burn_in_area_->setBorderColor(Qt::transparent);
  trace_->setName(tr("samples"));
  running_mean_->setName(tr("running mean"));
  QPen mean_pen(QColor(200, 40, 40));
  mean_pen.setWidthF(2.0);
  running_mean_->setPen(mean_pen);
  // The shading goes first so that the lines are drawn over it.
  AddSeries(burn_in_area_);
  AddSeries(trace_);
  AddSeries(running_mean_);
  // The theme's 2 px pen makes Qt stroke the min/max zigzag with joins (QStroker, atan2 per
  // vertex): measured, that was most of a redraw. A 1 px cosmetic pen takes the raster
  // engine's fast line path and draws a min/max envelope just as well.
  QPen trace_pen = trace_->pen();
  trace_pen.setWidthF(1.0);
  trace_pen.setCosmetic(true);
  trace_->setPen(trace_pen);
  single_colour_ = trace_pen.color();  // the theme's: one chain looks as before chains existed
  SetAxisTitles(tr("iteration"), tr("value"));
}

void TracePlot::SetParameter(const QString& name, const QString& unit) {
  SetTitle(name);
  SetAxisTitles(tr("iteration"), unit.isEmpty() ? name : tr("%1 [%2]").arg(name, unit));
}

QLineSeries* TracePlot::chain_series(int chain) const {
  if (chain == 0) return trace_;
  if (chain < 0 || chain >= chain_count_) return nullptr;
  return extra_chains_[static_cast<std::size_t>(chain - 1)];
}

void TracePlot::SetChainCount(int chains) {
  chains = std::max(chains, 1);
  if (chains == chain_count_) return;
  chain_count_ = chains;
  while (static_cast<int>(extra_chains_.size()) < chains - 1) {
    auto* series = new QLineSeries(this);
    AddSeries(series);
    extra_chains_.push_back(series);
  }
  while (static_cast<int>(extra_chains_.size()) > chains - 1) {
    chart()->removeSeries(extra_chains_.back());
    delete extra_chains_.back();
    extra_chains_.pop_back();
  }
  const bool several = chains > 1;
  trace_->setName(several ? ChainName(0) : tr("samples"));
  running_mean_->setVisible(!several);
  // Several chains: their names fill a narrow plot's legend; the grey shading needs none.
  for (QAbstractSeries* series : {static_cast<QAbstractSeries*>(running_mean_),
                                  static_cast<QAbstractSeries*>(burn_in_area_)}) {
    for (QLegendMarker* marker : chart()->legend()->markers(series)) marker->setVisible(!several);
  }
  for (int c = 0; c < chains; ++c) {
    QLineSeries* series = chain_series(c);
    QPen pen = series->pen();
    pen.setWidthF(1.0);
    pen.setCosmetic(true);
    if (several) pen.setColor(ChainColor(c));
    series->setPen(pen);
    if (c > 0) series->setName(ChainName(c));
  }
  if (!several) {
    QPen pen = trace_->pen();
    pen.setColor(single_colour_);
    trace_->setPen(pen);
  }
}

void TracePlot::SetChains(const std::vector<std::vector<double>>& chains, int first_iteration) {
  if (chains.size() <= 1) {
    SetData(chains.empty() ? nullptr : chains[0].data(),
            chains.empty() ? 0 : static_cast<int>(chains[0].size()), first_iteration);
    return;
  }
  SetChainCount(static_cast<int>(chains.size()));
  first_iteration_ = first_iteration;
  const int columns = DecimationColumns();
  int longest = 0;
  double low = 0.0;
  double high = 1.0;
  bool any = false;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const int count = static_cast<int>(chains[c].size());
    longest = std::max(longest, count);
    chain_series(static_cast<int>(c))
        ->replace(ToPointList(DecimateMinMax(chains[c].data(), count, first_iteration, columns)));
    double chain_low = 0.0;
    double chain_high = 0.0;
    if (FiniteMinMax(chains[c].data(), count, &chain_low, &chain_high)) {
      low = any ? std::min(low, chain_low) : chain_low;
      high = any ? std::max(high, chain_high) : chain_high;
      any = true;
    }
  }
  count_ = longest;
  running_mean_->clear();
  SetPaddedRange(y_axis(), low, high);
  SetNiceRange(x_axis(), first_iteration, first_iteration + std::max(longest - 1, 1));
  UpdateBurnInShading();
}

void TracePlot::SetData(const double* values, int count, int first_iteration) {
  SetChainCount(1);
  count = std::max(count, 0);
  first_iteration_ = first_iteration;
  count_ = count;
  const int columns = DecimationColumns();
  trace_->replace(ToPointList(DecimateMinMax(values, count, first_iteration, columns)));

  // Cumulative mean; a non-finite sample repeats the previous mean (NaN until the first finite).
  std::vector<double> mean(static_cast<std::size_t>(count));
  double sum = 0.0;
  int finite = 0;
  for (int i = 0; i < count; ++i) {
    if (std::isfinite(values[i])) {
      sum += values[i];
      ++finite;
    }
    mean[i] = finite > 0 ? sum / finite : std::nan("");
  }
  running_mean_->replace(ToPointList(DecimateMinMax(mean.data(), count, first_iteration, columns)));

  double low = 0.0;
  double high = 1.0;
  FiniteMinMax(values, count, &low, &high);
  SetPaddedRange(y_axis(), low, high);
  SetNiceRange(x_axis(), first_iteration, first_iteration + std::max(count - 1, 1));
  UpdateBurnInShading();
}

void TracePlot::SetBurnIn(int burn_in_iterations) {
  burn_in_ = std::max(burn_in_iterations, 0);
  UpdateBurnInShading();
}

void TracePlot::UpdateBurnInShading() {
  const double start = first_iteration_;
  const double end = std::min<double>(burn_in_, first_iteration_ + std::max(count_ - 1, 0));
  if (count_ == 0 || end <= start) {
    burn_in_upper_->clear();
    burn_in_lower_->clear();
    return;
  }
  // The rectangle spans the full visible height, whatever the axis range is now.
  const double top = y_axis()->max();
  const double bottom = y_axis()->min();
  burn_in_upper_->replace(QList<QPointF>{{start, top}, {end, top}});
  burn_in_lower_->replace(QList<QPointF>{{start, bottom}, {end, bottom}});
}

}  // namespace bps::widgets
