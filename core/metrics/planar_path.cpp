#include "metrics/planar_path.h"

namespace bps {

bool HasPlanarPath(const Plant& plant) { return plant.task().tracking.has_value(); }

PlanarPath ComputePlanarPath(const ExperimentModel& model,
                                     const Trajectory& trajectory) {
  PlanarPath path;
  const Plant& plant = model.plant();
  const std::optional<PlanarTracking> tracking = plant.task().tracking;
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

}  // namespace bps
