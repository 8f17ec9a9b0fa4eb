#include "figures/figure_run.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiment/presets/presets.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/types/algorithms/pmmh_type.h"

namespace bps {
namespace {

int ScaledCount(int count, double fraction) {
  return static_cast<int>(std::max(1L, std::lround(count * fraction)));
}

// The iteration count times `fraction`; an adaptive chain's pre-run (and freeze point) scale
// with it, or a scaled run would be all pre-run and never adapt.
void ScaleIterations(Experiment& experiment, double fraction) {
  if (fraction == 1.0) return;
  experiment.algorithm.set_iterations(ScaledCount(experiment.algorithm.iterations(), fraction));
  if (!experiment.algorithm.Holds<PmmhSpec>()) return;
  PmmhSpec& pmmh = experiment.algorithm.As<PmmhSpec>();
  if (!pmmh.adaptive) return;
  AdaptiveMetropolisOptions& adaptive = *pmmh.adaptive;
  adaptive.pre_run = static_cast<int>(std::lround(adaptive.pre_run * fraction));
  if (adaptive.freeze_after > 0) {
    adaptive.freeze_after =
        std::max(adaptive.pre_run + 1, ScaledCount(adaptive.freeze_after, fraction));
  }
}

Experiment PresetExperiment(const std::string& name, const FigureSpec& spec) {
  const std::optional<std::string> json = PresetJson(name);
  if (!json) {
    throw std::invalid_argument("figure " + spec.id + ": unknown preset '" + name + "'");
  }
  Experiment experiment = ParseExperiment(*json);
  if (experiment.name.empty()) experiment.name = name;  // as PlanGroup names them
  return experiment;
}

ComparePlan PlanFigure(const FigureSpec& spec, const FigureOptions& options) {
  if (options.runs && *options.runs < 1) {
    throw std::invalid_argument("figure " + spec.id + ": runs must be at least 1, got " +
                                std::to_string(*options.runs));
  }
  const double fraction = options.iteration_fraction;
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    throw std::invalid_argument("figure " + spec.id +
                                ": iteration fraction must be in (0, 1], got " +
                                std::to_string(fraction));
  }
  std::vector<std::string> names = spec.presets;
  if (names.empty()) {
    if (spec.group.empty()) {
      throw std::invalid_argument("figure " + spec.id + " names neither presets nor a group");
    }
    names = PresetsInGroup(spec.group);
    if (names.empty()) {
      throw std::invalid_argument("figure " + spec.id + ": unknown comparison group '" +
                                  spec.group + "'");
    }
  }
  std::vector<Experiment> experiments;
  for (const std::string& name : names) {
    Experiment experiment = PresetExperiment(name, spec);
    ScaleIterations(experiment, fraction);
    experiments.push_back(std::move(experiment));
  }
  CompareOptions compare;
  compare.runs = options.runs.value_or(spec.runs);
  if (compare.runs < 1) {
    throw std::invalid_argument("figure " + spec.id + ": runs must be at least 1, got " +
                                std::to_string(compare.runs));
  }
  compare.seed = options.seed;
  return MakeComparePlan(experiments, compare);
}

}  // namespace

FigureRun::FigureRun(const FigureSpec& spec, const FigureOptions& options)
    : spec_(spec),
      options_(options),
      comparison_(std::make_unique<Comparison>(PlanFigure(spec, options))) {}

FigureRun::~FigureRun() = default;

bool FigureRun::Step() {
  if (!comparison_->Step()) return false;
  FigureRunRecord record;
  record.run = comparison_->finished_runs().back();
  const std::vector<IterationRecord>& rows = comparison_->runner()->records();
  const int dimension = rows.empty() ? 0 : static_cast<int>(rows.front().theta.size());
  record.theta.assign(static_cast<std::size_t>(dimension), {});
  for (const IterationRecord& row : rows) {
    if (row.chain != 0) continue;
    record.iterations.push_back(row.iteration);
    for (int k = 0; k < dimension && k < row.theta.size(); ++k) {
      record.theta[k].push_back(row.theta[k]);
    }
  }
  records_.push_back(std::move(record));
  return true;
}

bool FigureRun::done() const { return comparison_->done(); }

double FigureRun::progress() const {
  const long long planned = comparison_->rollouts_planned();
  if (planned <= 0) return done() ? 1.0 : 0.0;
  return std::clamp(static_cast<double>(comparison_->rollouts_done()) / planned, 0.0, 1.0);
}

const ComparePlan& FigureRun::plan() const { return comparison_->plan(); }

FigureData FigureRun::Build() const {
  if (!done()) throw std::logic_error("FigureRun::Build before every run finished");
  return BuildFigure(spec_, plan(), records_, options_);
}

}  // namespace bps
