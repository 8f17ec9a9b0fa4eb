#include "compare/compare_plan.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "experiment/presets/presets.h"

namespace bps {


long long ComparePlan::iterations_planned() const {
  long long total = 0;
  for (const CompareEntry& entry : entries) total += 1LL * entry.iterations * runs;
  return total;
}

long long ComparePlan::rollouts_planned() const {
  long long total = 0;
  for (const CompareEntry& entry : entries) total += entry.rollouts_per_run * runs;
  return total;
}

int AlgorithmRank(const std::string& type) { return AlgorithmOrder(type); }

std::uint64_t RunSeed(std::uint64_t first_seed, int run) {
  return first_seed + static_cast<std::uint64_t>(run - 1);
}

Experiment RunExperimentOf(const CompareEntry& entry, int run) {
  Experiment experiment = entry.experiment;
  experiment.seed = RunSeed(entry.experiment.seed, run);
  return experiment;
}

ComparePlan MakeComparePlan(const std::vector<Experiment>& experiments,
                            const CompareOptions& options) {
  if (options.runs < 1) throw std::invalid_argument("a comparison needs at least one run");
  if (options.iterations && *options.iterations < 1) {
    throw std::invalid_argument("a comparison needs at least one iteration per run");
  }
  const std::uint64_t last_offset = static_cast<std::uint64_t>(options.runs - 1);
  ComparePlan plan;
  plan.runs = options.runs;
  for (const Experiment& experiment : experiments) {
    CompareEntry entry{experiment.name, experiment};
    if (options.iterations) entry.experiment.algorithm.set_iterations(*options.iterations);
    if (options.seed) entry.experiment.seed = *options.seed;
    if (entry.experiment.seed > std::numeric_limits<std::uint64_t>::max() - last_offset) {
      throw std::invalid_argument("seed " + std::to_string(entry.experiment.seed) +
                                  " too large for " + std::to_string(options.runs) +
                                  " consecutive seeds");
    }
    ValidateExperiment(entry.experiment);
    const AlgorithmFacts facts = DescribeAlgorithm(entry.experiment);
    entry.iterations = facts.iterations;
    entry.rollouts_per_iteration = facts.rollouts_per_iteration;
    entry.rollouts_per_run = facts.planned_rollouts();
    plan.entries.push_back(std::move(entry));
  }
  std::stable_sort(plan.entries.begin(), plan.entries.end(),
                   [](const CompareEntry& a, const CompareEntry& b) {
                     return AlgorithmRank(a.experiment.algorithm.type()) <
                            AlgorithmRank(b.experiment.algorithm.type());
                   });
  return plan;
}

ComparePlan PlanGroup(const std::string& group, const CompareOptions& options) {
  std::vector<Experiment> experiments;
  for (const std::string& name : PresetsInGroup(group)) {
    Experiment experiment = ParseExperiment(*PresetJson(name));
    if (experiment.name.empty()) experiment.name = name;  // presets name themselves
    experiments.push_back(std::move(experiment));
  }
  return MakeComparePlan(experiments, options);
}

}  // namespace bps
