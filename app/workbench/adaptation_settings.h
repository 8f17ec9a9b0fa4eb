#pragma once
/// What the adaptation plot marks, read from the experiment file's algorithm section by key
/// name (wherever the algorithm nests them): "pre_run", the iterations of the fixed-covariance
/// pre-run, and "target_acceptance" (SPEC.md 6.7). By name, so that the view needs no header of
/// the adaptive sampler's options, and a plain PMMH run simply has neither.

#include "experiment/experiment.h"

namespace bps::workbench {

struct AdaptationSettings {
  int pre_run = 0;                 ///< last iteration of the pre-run; 0: none given
  double target_acceptance = -1.0; ///< in (0, 1); -1: none given
};

/// The first "pre_run" (a non-negative integer) and "target_acceptance" (a number) found in a
/// depth-first walk of the algorithm section's JSON; the defaults of AdaptationSettings where
/// the section has none. Never throws: an experiment that cannot be written gives the defaults.
AdaptationSettings ReadAdaptationSettings(const bps::Experiment& experiment);

}  // namespace bps::workbench
