#include "pantograph_path.h"

#include "plants/pantograph/pantograph.h"

namespace bps::workbench {

PantographPath ComputePantographPath(const bps::ExperimentModel& model,
                                     const bps::Trajectory& trajectory) {
  PantographPath path;
  const auto* plant = dynamic_cast<const bps::PantographPlant*>(&model.plant());
  if (plant == nullptr) return path;
  const int steps = trajectory.steps();
  path.reference_xy.reserve(2 * static_cast<std::size_t>(steps));
  path.actual_xy.reserve(2 * static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const double* s = trajectory.states.data() + static_cast<std::size_t>(i) * trajectory.state_dim;
    const Eigen::Vector2d reference =
        plant->Reference(s[bps::PantographPlant::kTime]).position;
    const Eigen::Vector2d actual = plant->EndEffector(s);
    path.reference_xy.insert(path.reference_xy.end(), {reference.x(), reference.y()});
    path.actual_xy.insert(path.actual_xy.end(), {actual.x(), actual.y()});
  }
  return path;
}

}  // namespace bps::workbench
