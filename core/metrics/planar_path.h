#pragma once
/// The end-effector path of a test run and its reference, for the Path plot and the
/// time-response export (metres, interleaved x0, y0, x1, y1, ...), from the plant's own output
/// signals (Plant::OutputSignals, located by PlantTask::tracking): the pantograph's today, any
/// planar tracking plant's tomorrow.

#include <vector>

#include "experiment/experiment.h"
#include "rollout/episode.h"

namespace bps {

struct PlanarPath {
  std::vector<double> reference_xy;  ///< the reference at each step's time
  std::vector<double> actual_xy;     ///< the end effector at each step (forward kinematics)
};

/// True when the plant's task tracks a planar path (the Path tab and path.csv are shown).
bool HasPlanarPath(const Plant& plant);

/// Empty paths unless `model`'s plant has a planar path (HasPlanarPath).
PlanarPath ComputePlanarPath(const ExperimentModel& model,
                                     const Trajectory& trajectory);

}  // namespace bps
