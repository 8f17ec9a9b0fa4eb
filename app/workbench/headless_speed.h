#pragma once
/// The benchmark's reference: how fast an experiment's run goes with no GUI at all.

#include "experiment/experiment.h"

namespace bps::workbench {

/// Builds the experiment's runner (ExperimentRunner::Make, the experiment's seed) and, on the
/// calling thread, calls Initialize() (not timed: PMMH's iteration 0) and then Step()
/// min(iterations, iterations_total) times, timed with a steady clock. Returns those steps per
/// wall second. Throws ExperimentError for a bad experiment, std::invalid_argument when
/// iterations < 1.
double HeadlessIterationsPerSecond(const Experiment& experiment, int iterations);

}  // namespace bps::workbench
