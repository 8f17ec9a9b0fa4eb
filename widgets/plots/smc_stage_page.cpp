#include "plots/smc_stage_page.h"

#include <algorithm>
#include <cmath>

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "plots/smc_stage_histogram_panel.h"
#include "plots/smc_stage_histogram_plot.h"
#include "plots/smc_stage_rate_plot.h"
#include "plots/smc_stage_temperature_plot.h"

namespace bps::widgets {
namespace {
// The stage plots' row: tall enough for a title, a legend and a readable [0, 1] axis.
constexpr int kStagePlotHeight = 250;
// Stages overlaid in each histogram: the first, three between, the newest.
constexpr int kOverlaidStages = 5;
}  // namespace

SmcStagePage::SmcStagePage(QWidget* parent) : QWidget(parent) {
  temperature_ = new SmcStageTemperaturePlot(this);
  rates_ = new SmcStageRatePlot(this);
  histograms_ = new SmcStageHistogramPanel(this);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  legend_ = new QLabel(this);
  legend_->setWordWrap(true);
  legend_->setTextFormat(Qt::RichText);
  auto* top = new QHBoxLayout;
  top->addWidget(temperature_, 1);
  top->addWidget(rates_, 1);
  temperature_->setMinimumHeight(kStagePlotHeight);
  rates_->setMinimumHeight(kStagePlotHeight);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(summary_);
  layout->addWidget(legend_);
  layout->addWidget(histograms_, 2);
}

void SmcStagePage::BeginRun(const QStringList& names, const QStringList& units, int population,
                            double target_ess) {
  population_ = std::max(population, 1);
  table_ = SmcStageTable{};
  overlaid_.clear();
  histograms_->SetParameters(names, units);
  rates_->SetTargetEss(target_ess);
  temperature_->SetStages(table_);
  rates_->SetStages(table_);
  summary_->setText(tr("No stage yet."));
  legend_->clear();
}

void SmcStagePage::SetRows(const std::vector<std::vector<double>>& theta,
                           const std::vector<std::vector<double>>& values) {
  table_ = ReadSmcStages(values);
  overlaid_ = PickSmcStages(table_, population_, kOverlaidStages);
  temperature_->SetStages(table_);
  rates_->SetStages(table_);
  histograms_->SetStages(theta, table_, overlaid_);
  QStringList entries;
  const int shown = static_cast<int>(overlaid_.size());
  for (int j = 0; j < shown; ++j) {
    const auto s = static_cast<std::size_t>(overlaid_[static_cast<std::size_t>(j)]);
    entries << QStringLiteral("<span style=\"color:%1; font-size:large\">&#9632;</span>&nbsp;%2")
                   .arg(SmcStageColor(j, shown).name(),
                        tr("stage %1, β %2").arg(table_.stage[s]).arg(table_.beta[s], 0, 'g', 3)
                            .toHtmlEscaped()
                            .replace(QLatin1Char(' '), QStringLiteral("&nbsp;")));  // one line each
  }
  legend_->setText(entries.join(QStringLiteral(" &nbsp;&nbsp; ")));
  const int newest = table_.NewestComplete(population_);
  if (newest < 0) {
    summary_->setText(tr("No complete stage yet."));
    return;
  }
  const auto at = static_cast<std::size_t>(newest);
  summary_->setText(
      tr("Newest stage %1: temperature β = %2, log evidence %3; %n particles per stage. Below, "
         "each parameter's population at the first, some intermediate and the newest stage, "
         "lighter to darker:",
         nullptr, population_)
          .arg(table_.stage[at])
          .arg(table_.beta[at], 0, 'g', 4)
          .arg(table_.log_evidence[at], 0, 'f', 2));
}

}  // namespace bps::widgets
