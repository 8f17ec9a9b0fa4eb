#include "device_setup.h"

#include <algorithm>

#include "experiment/experiment.h"

namespace bps::emulator {

std::optional<DeviceSetup> MakeDeviceSetup(const EmulatorOptions& options, std::string* error) {
  DeviceSetup setup;
  if (options.experiment_path.empty()) {
    setup.plant.control_law = PantographControlLaw::kPlainPd;
    setup.plant.workspace_x_min = -0.11;
    setup.plant.workspace_x_max = 0.11;
    setup.plant.workspace_y_min = -0.17;
    setup.plant.workspace_y_max = 0.33;
  } else {
    try {
      const Experiment experiment = LoadExperimentFile(options.experiment_path);
      if (!experiment.plant.Holds<PantographParameters>()) {
        *error = options.experiment_path + ": plant.type is '" + experiment.plant.type() +
                 "'; the emulator simulates a pantograph";
        return std::nullopt;
      }
      setup.plant = experiment.plant.As<PantographParameters>();
    } catch (const std::exception& e) {
      *error = options.experiment_path + ": " + e.what();
      return std::nullopt;
    }
  }
  std::string problem;
  if (!setup.plant.IsValid(&problem)) {
    *error = "the plant: " + problem;
    return std::nullopt;
  }
  link::DeviceLimits& limits = setup.device.limits;
  limits.torque_limit = options.torque_limit > 0.0 ? options.torque_limit
                                                   : setup.plant.torque_limit;
  limits.workspace_x_min = setup.plant.workspace_x_min;
  limits.workspace_x_max = setup.plant.workspace_x_max;
  limits.workspace_y_min = setup.plant.workspace_y_min;
  limits.workspace_y_max = setup.plant.workspace_y_max;
  limits.watchdog_ms = static_cast<std::uint16_t>(options.watchdog_ms);
  limits.control_rate_hz = static_cast<std::uint16_t>(std::lround(1.0 / setup.plant.dt));
  setup.device.plant = setup.plant;
  setup.device.device_name = "bps-pantograph-emulator";
  // The simulated motors can give what the device allows; the device enforces its limit.
  setup.plant.torque_limit = std::max(setup.plant.torque_limit, limits.torque_limit);
  return setup;
}

}  // namespace bps::emulator
