// BuildFigure (figure_run.h): the inputs every part reads, the parts in the spec's order, the
// layout and the notes. The parts themselves are in figure_curves.cpp, figure_samples.cpp and
// figure_test_runs.cpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <stdexcept>

#include "experiment/types/algorithms/pmmh_type.h"
#include "figures/display_unit.h"
#include "figures/entry_labels.h"
#include "figures/figure_parts.h"
#include "rollout/plant.h"
#include "rollout/policy.h"

namespace bps {
namespace internal {

FigureInputs::FigureInputs(const FigureSpec& spec, const ComparePlan& plan,
                           const std::vector<FigureRunRecord>& records)
    : spec_(spec), plan_(plan), labels_(EntryLabels(plan)), runs_(plan.entries.size()) {
  for (const CompareEntry& entry : plan_.entries) {
    models_.push_back(std::make_unique<ExperimentModel>(entry.experiment));
  }
  for (const FigureRunRecord& record : records) {
    const int e = record.run.entry;
    if (e < 0 || e >= entries()) {
      throw std::invalid_argument("figure " + spec.id + ": a run of entry " +
                                  std::to_string(e) + ", but the plan has " +
                                  std::to_string(entries()) + " entries");
    }
    runs_[e].push_back(&record);
  }
  for (std::vector<const FigureRunRecord*>& runs : runs_) {
    std::stable_sort(runs.begin(), runs.end(),
                     [](const FigureRunRecord* a, const FigureRunRecord* b) {
                       return a->run.run < b->run.run;
                     });
  }
}

FigureInputs::~FigureInputs() = default;

const FigureRunRecord* FigureInputs::first_run(int e) const {
  return runs_[e].empty() ? nullptr : runs_[e].front();
}

int FigureInputs::parameter_dim(int e) const { return model(e).policy().parameter_dim(); }

FigureAxis FigureInputs::ParameterAxis(int e, int k) const {
  const ExperimentModel& m = model(e);
  const std::vector<std::string> names = m.policy().parameter_names();
  const std::vector<std::string> units =
      m.policy().parameter_units(m.plant().state_units(), m.plant().action_units());
  const std::size_t index = static_cast<std::size_t>(k);
  const std::string name = index < names.size() ? names[index] : "theta_" + std::to_string(k + 1);
  const std::string unit = index < units.size() ? units[index] : "";
  return MakeAxis(name, unit, plant_type(e));
}

bool FigureInputs::is_mcmc(int e) const { return entry(e).experiment.algorithm.Holds<PmmhSpec>(); }

FigureAxis MakeAxis(const std::string& quantity, const std::string& unit,
                    const std::string& plant_type) {
  const DisplayUnit display = DisplayUnitOf(unit, plant_type);
  FigureAxis axis;
  axis.quantity = quantity;
  axis.unit = unit;
  axis.display_unit = display.unit;
  axis.display_scale = display.scale;
  return axis;
}

int LastQuarterBegin(int rows) { return rows - std::max(1, (rows - 1) / 4); }

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " and " : ", ";
    text += names[i];
  }
  return text;
}

void KeepOutlierOffAxis(FigurePanel& panel, FigureData& figure) {
  struct Extent {
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
    void Add(double value) {
      if (!std::isfinite(value)) return;
      low = std::min(low, value);
      high = std::max(high, value);
    }
    bool empty() const { return !(low <= high); }
    double span() const { return high - low; }
  };
  if (panel.series.size() < 2 || panel.y.log_scale) return;
  std::vector<Extent> extents(panel.series.size());
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const FigureSeries& series = panel.series[s];
    for (double value : series.y) extents[s].Add(value);
    for (double value : series.low) extents[s].Add(value);
    for (double value : series.high) extents[s].Add(value);
  }
  std::size_t widest = 0;
  for (std::size_t s = 1; s < extents.size(); ++s) {
    if (extents[s].span() > extents[widest].span()) widest = s;
  }
  Extent others;
  for (std::size_t s = 0; s < extents.size(); ++s) {
    if (s == widest || extents[s].empty()) continue;
    others.Add(extents[s].low);
    others.Add(extents[s].high);
  }
  if (others.empty() || extents[widest].empty()) return;
  // A flat rest (a constant curve) still needs room to show: measure it against its magnitude.
  const double scale = std::max(others.span(), 1e-3 * std::max(std::abs(others.low),
                                                                 std::abs(others.high)));
  if (!(scale > 0.0) || extents[widest].span() <= kOutlierSpanRatio * scale) return;
  panel.y.view_low = others.low;
  panel.y.view_high = others.high;
  const Extent& outlier = extents[widest];
  const double reach = std::abs(outlier.low - others.low) > std::abs(outlier.high - others.high)
                           ? outlier.low
                           : outlier.high;
  char value[32];
  std::snprintf(value, sizeof value, "%.3g", reach * panel.y.display_scale);
  figure.notes.push_back(panel.series[widest].name + " leaves the axis (its " +
                         panel.y.quantity + " reaches " + value +
                         (panel.y.display_unit.empty() ? "" : " " + panel.y.display_unit) + ")");
}

}  // namespace internal

namespace {

using internal::FigureInputs;

// Panels in `columns` columns: up to three side by side, four as two by two.
int ColumnsFor(int panels) { return panels <= 3 ? std::max(1, panels) : panels == 4 ? 2 : 3; }

void AddPart(FigurePart part, const FigureInputs& inputs, FigureData& figure) {
  switch (part) {
    case FigurePart::kNormalisedReturn:
      return internal::AddNormalisedReturn(inputs, figure);
    case FigurePart::kConvergence:
      return internal::AddConvergence(inputs, figure);
    case FigurePart::kTraces:
      return internal::AddTraces(inputs, figure);
    case FigurePart::kHistograms:
      return internal::AddHistograms(inputs, figure);
    case FigurePart::kTestRuns:
      return internal::AddTestRuns(inputs, figure);
    case FigurePart::kPaths:
      return internal::AddPaths(inputs, figure);
    case FigurePart::kScatter:
      return internal::AddScatter(inputs, figure);
  }
}

std::string FormatFraction(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", fraction);
  return text;
}

}  // namespace

FigureData BuildFigure(const FigureSpec& spec, const ComparePlan& plan,
                       const std::vector<FigureRunRecord>& records,
                       const FigureOptions& options) {
  const FigureInputs inputs(spec, plan, records);
  FigureData figure;
  figure.id = spec.id;
  figure.numbers = spec.numbers;
  figure.title = spec.title;
  if (!spec.note.empty()) figure.notes.push_back(spec.note);
  if (plan.runs != spec.runs) {
    figure.notes.push_back(std::to_string(plan.runs) + (plan.runs == 1 ? " run" : " runs") +
                           ", not " + std::to_string(spec.runs));
  }
  if (options.iteration_fraction != 1.0) {
    figure.notes.push_back("iterations scaled by " + FormatFraction(options.iteration_fraction));
  }
  if (options.seed) figure.notes.push_back("first seed " + std::to_string(*options.seed));

  // The columns: a trace part's (one per preset) rules, since its panels form a grid; else the
  // widest part's. The parts' panels follow one another row by row. One preset's traces are a
  // single column, which for the ballbot's 30 gains would be 30 rows of slivers: they flow
  // row by row like any other panels instead (the order is the same).
  int columns = 0;
  bool traces = false;
  for (FigurePart part : spec.parts) {
    const std::size_t before = figure.panels.size();
    AddPart(part, inputs, figure);
    const int added = static_cast<int>(figure.panels.size() - before);
    if (part == FigurePart::kTraces && added > 0) {
      columns = inputs.entries() > 1 ? inputs.entries() : ColumnsFor(added);
      traces = true;
    } else if (!traces) {
      columns = std::max(columns, ColumnsFor(added));
    }
  }
  figure.columns = std::max(1, columns);
  return figure;
}

}  // namespace bps
