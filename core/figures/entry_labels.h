#pragma once
/// The names a figure's legend gives its presets (issue 14): what a reader of the thesis calls
/// them, "MCMC", "eNAC", "GPOMDP", rather than file names. Where two presets of a figure share
/// an algorithm, the label adds what tells them apart: the reward ("eNAC, absolute reward"),
/// the particle count ("MCMC, N = 10"), else the words of their preset names that differ
/// ("MCMC, large").

#include <string>
#include <vector>

#include "compare/compare_plan.h"

namespace bps {

/// One label per entry of `plan`, in its order; all different (the preset names where nothing
/// shorter tells two entries apart).
std::vector<std::string> EntryLabels(const ComparePlan& plan);

/// The algorithm as the thesis names it: pmmh "MCMC" ("adaptive MCMC" with the adaptive
/// proposal), enac "eNAC", gpomdp "GPOMDP", reinforce "REINFORCE", adaptive_pd "adaptive PD";
/// another type as it is spelt.
std::string AlgorithmLabel(const Experiment& experiment);

}  // namespace bps
