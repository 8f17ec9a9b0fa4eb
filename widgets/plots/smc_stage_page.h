#pragma once
/// The stage view of a tempered SMC run (issue 13): above, the temperature against the stage
/// and the stage's ESS fraction and move acceptance; below, per parameter, the population's
/// histograms at the first, a few intermediate and the newest complete stage, overlaid. Drawn
/// from the run's rows alone (the runner repeats the stage figures on every record,
/// smc_stage_table.h).

#include <vector>

#include <QStringList>
#include <QWidget>

#include "plots/smc_stage_table.h"

class QLabel;

namespace bps::widgets {

class SmcStageHistogramPanel;
class SmcStageRatePlot;
class SmcStageTemperaturePlot;

class SmcStagePage : public QWidget {
  Q_OBJECT

 public:
  explicit SmcStagePage(QWidget* parent = nullptr);

  /// A new run: the parameters' names and units, M records per stage, and the schedule's
  /// target ESS fraction (NaN for a fixed schedule). Clears the plots.
  void BeginRun(const QStringList& names, const QStringList& units, int population,
                double target_ess);
  /// Every row so far: theta[k][i] is parameter k of row i, values[c][i] value column c of
  /// row i (SmcValueColumn). Redraws the plots.
  void SetRows(const std::vector<std::vector<double>>& theta,
               const std::vector<std::vector<double>>& values);

  /// The table drawn last, and the stages its histograms overlay (indices into it).
  const SmcStageTable& table() const { return table_; }
  const std::vector<int>& overlaid() const { return overlaid_; }
  int population() const { return population_; }

  SmcStageTemperaturePlot* temperature() const { return temperature_; }
  SmcStageRatePlot* rates() const { return rates_; }
  SmcStageHistogramPanel* histograms() const { return histograms_; }
  QLabel* summary() const { return summary_; }
  /// The histograms' legend: a swatch and "stage s, β b" per overlaid stage.
  QLabel* legend() const { return legend_; }

 private:
  SmcStageTemperaturePlot* temperature_ = nullptr;
  SmcStageRatePlot* rates_ = nullptr;
  SmcStageHistogramPanel* histograms_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* legend_ = nullptr;
  SmcStageTable table_;
  std::vector<int> overlaid_;
  int population_ = 1;
};

}  // namespace bps::widgets
