#pragma once
/// Internal to core/figures: what every part builder of BuildFigure (figure_run.h) reads, and
/// the builders themselves, one per FigurePart (figure_curves.cpp, figure_samples.cpp,
/// figure_test_runs.cpp). Each appends its panels and its notes to the figure.

#include <memory>
#include <string>
#include <vector>

#include "compare/compare_plan.h"
#include "experiment/experiment.h"
#include "figures/figure_catalog.h"
#include "figures/figure_data.h"
#include "figures/figure_run.h"

namespace bps::internal {

/// The figure's runs sorted by entry and run, and each entry's model (for its plant's signals
/// and its policy's parameters).
class FigureInputs {
 public:
  /// Throws std::invalid_argument for a record whose entry is not in `plan`.
  FigureInputs(const FigureSpec& spec, const ComparePlan& plan,
               const std::vector<FigureRunRecord>& records);
  ~FigureInputs();

  const FigureSpec& spec() const { return spec_; }
  const ComparePlan& plan() const { return plan_; }
  int entries() const { return static_cast<int>(plan_.entries.size()); }
  const CompareEntry& entry(int e) const { return plan_.entries[e]; }
  /// Entry e's name in legends and panel titles (EntryLabels: "MCMC", "eNAC, absolute reward").
  const std::string& label(int e) const { return labels_[e]; }
  const ExperimentModel& model(int e) const { return *models_[e]; }
  /// Entry e's runs in run order; empty when none ran.
  const std::vector<const FigureRunRecord*>& runs(int e) const { return runs_[e]; }
  /// Entry e's run 1 (or its first run when run 1 is missing); nullptr when none ran.
  const FigureRunRecord* first_run(int e) const;
  /// The experiment's plant type ("pantograph"), for DisplayUnitOf.
  const std::string& plant_type(int e) const { return entry(e).experiment.plant.type(); }
  /// The axis of entry e's parameter k: its name and its unit (Policy::parameter_units),
  /// displayed as DisplayUnitOf says.
  FigureAxis ParameterAxis(int e, int k) const;
  int parameter_dim(int e) const;
  /// MCMC: the samples are a posterior's (histograms, scatter plots), the point estimate the
  /// mean of their last quarter.
  bool is_mcmc(int e) const;

 private:
  const FigureSpec& spec_;
  const ComparePlan& plan_;
  std::vector<std::unique_ptr<ExperimentModel>> models_;
  std::vector<std::string> labels_;
  std::vector<std::vector<const FigureRunRecord*>> runs_;
};

/// An axis of quantity `quantity` in SI unit `unit`, shown in DisplayUnitOf(unit, plant_type).
FigureAxis MakeAxis(const std::string& quantity, const std::string& unit,
                    const std::string& plant_type);

/// The first row of the last quarter of a chain's `rows` samples (row 0 the initial state):
/// rows - max(1, (rows - 1) / 4), the window PmmhRunner::PointEstimate averages.
int LastQuarterBegin(int rows);

/// When one series of `panel` spans more than kOutlierSpanRatio times the range of all the
/// others together (a diverging REINFORCE curve, a test run that fell), sets panel.y's view
/// to the others' range and notes "<series> leaves the axis (its <quantity> reaches V)", so
/// that the others stay readable. Needs at least two series; the data are unchanged.
void KeepOutlierOffAxis(FigurePanel& panel, FigureData& figure);
inline constexpr double kOutlierSpanRatio = 10.0;

/// "a, b and c".
std::string JoinNames(const std::vector<std::string>& names);

void AddNormalisedReturn(const FigureInputs& inputs, FigureData& figure);
void AddConvergence(const FigureInputs& inputs, FigureData& figure);
void AddTraces(const FigureInputs& inputs, FigureData& figure);
void AddHistograms(const FigureInputs& inputs, FigureData& figure);
void AddScatter(const FigureInputs& inputs, FigureData& figure);
void AddTestRuns(const FigureInputs& inputs, FigureData& figure);
void AddPaths(const FigureInputs& inputs, FigureData& figure);

}  // namespace bps::internal
