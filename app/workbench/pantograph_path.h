#pragma once
/// The pantograph's end-effector path of a test run and its circular reference, for the Path
/// plot and the time-response export (metres, interleaved x0, y0, x1, y1, ...).

#include <vector>

#include "experiment/experiment.h"
#include "rollout/episode.h"

namespace bps::workbench {

struct PantographPath {
  std::vector<double> reference_xy;  ///< the reference at each step's time
  std::vector<double> actual_xy;     ///< forward kinematics of each step's joint angles
};

/// Empty paths unless `model`'s plant is the pantograph.
PantographPath ComputePantographPath(const bps::ExperimentModel& model,
                                     const bps::Trajectory& trajectory);

}  // namespace bps::workbench
