#pragma once
/// The plan of a comparison (thesis 5.1-5.3): every experiment of a group run K times, run k
/// with the seed s + k - 1 (s = the experiment's seed), in table 5.3's order (MCMC, eNAC,
/// GPOMDP, REINFORCE, then adaptive PD). `bps compare` and the workbench's Compare window
/// both build their comparison from here, so the same group and seeds give the same runs.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiment/experiment.h"

namespace bps {

/// What the user may change about a group's presets before comparing them.
struct CompareOptions {
  int runs = 5;                         ///< K >= 1 runs per experiment (the thesis' 5.2: 5)
  std::optional<int> iterations;        ///< overrides every algorithm's iteration count
  std::optional<std::uint64_t> seed;    ///< the first run's seed for every experiment
};

/// One experiment of the comparison, overrides applied and validated.
struct CompareEntry {
  std::string name;       ///< the preset's name (a directory of `bps compare`'s output)
  Experiment experiment;  ///< run 1's experiment; run k adds k - 1 to its seed
  int iterations = 0;     ///< planned per run (adaptive PD: at most; it may stop earlier)
  int rollouts_per_iteration = 1;  ///< PMMH N, gradient batch size, adaptive PD 1
  /// Rollouts (episodes) of one run: PMMH (K + 1) N (it also estimates its initial state),
  /// gradient K x episodes, adaptive PD at most K.
  long long rollouts_per_run = 0;
};

struct ComparePlan {
  std::vector<CompareEntry> entries;  ///< table 5.3's order; one algorithm's by given order
  int runs = 1;
  long long iterations_planned() const;  ///< over all entries and runs
  long long rollouts_planned() const;    ///< the thesis' measure of equal load
};

/// The plan for `experiments` (each with its name: a preset's file stem); throws
/// ExperimentError for an invalid experiment after the overrides (named by the field) and
/// std::invalid_argument for runs < 1, iterations < 1, or a seed whose K consecutive seeds
/// overflow.
ComparePlan MakeComparePlan(const std::vector<Experiment>& experiments,
                            const CompareOptions& options);
/// The plan for the presets of `group` (PresetsInGroup), named by their preset names; empty
/// entries for an unknown group.
ComparePlan PlanGroup(const std::string& group, const CompareOptions& options);

/// The seed of run `run` (1-based) of an experiment whose first run has `first_seed`.
std::uint64_t RunSeed(std::uint64_t first_seed, int run);
/// The experiment of run `run` of `entry`: its seed is RunSeed(entry seed, run).
Experiment RunExperimentOf(const CompareEntry& entry, int run);

/// Position of an algorithm type in table 5.3's order: pmmh 0, enac 1, gpomdp 2, reinforce 3,
/// adaptive_pd 4, others 5.
int AlgorithmRank(const std::string& type);

}  // namespace bps
