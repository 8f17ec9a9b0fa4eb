#include "pantograph_path.h"

namespace bps::workbench {

bool HasPlanarPath(const bps::Plant& plant) { return plant.task().tracking.has_value(); }

PantographPath ComputePantographPath(const bps::ExperimentModel& model,
                                     const bps::Trajectory& trajectory) {
  PantographPath path;
  const bps::Plant& plant = model.plant();
  const std::optional<bps::PlanarTracking> tracking = plant.task().tracking;
  if (!tracking) return path;
  const int steps = trajectory.steps();
  std::vector<double> outputs(plant.OutputSignals().size());
  path.reference_xy.reserve(2 * static_cast<std::size_t>(steps));
  path.actual_xy.reserve(2 * static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const double* s = trajectory.states.data() + static_cast<std::size_t>(i) * trajectory.state_dim;
    const double* a =
        trajectory.actions.data() + static_cast<std::size_t>(i) * trajectory.action_dim;
    plant.Outputs(s, a, outputs.data());
    path.reference_xy.insert(path.reference_xy.end(),
                             {outputs[tracking->x_ref], outputs[tracking->y_ref]});
    path.actual_xy.insert(path.actual_xy.end(), {outputs[tracking->x], outputs[tracking->y]});
  }
  return path;
}

}  // namespace bps::workbench
