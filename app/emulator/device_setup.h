#pragma once
/// The simulated robot and the device's configuration from the options: the plant section of
/// --experiment (a pantograph), or by default the stock PantographParameters with the chapter
/// 6 workspace box of resources/presets/pantograph-ch6-pmmh.json (x -110..110 mm, y -170..330
/// mm, plain PD), so that the emulated robot is the one the simulation tunes. The device's
/// limits take the plant's box and torque limit unless --torque-limit says otherwise.

#include <optional>
#include <string>

#include "emulator_options.h"
#include "link/device/device_core.h"
#include "plants/pantograph/pantograph.h"

namespace bps::emulator {

struct DeviceSetup {
  PantographParameters plant;  ///< the simulated robot
  link::DeviceConfig device;
};

/// nullopt with *error (an unreadable or invalid experiment, a plant that is not a pantograph).
std::optional<DeviceSetup> MakeDeviceSetup(const EmulatorOptions& options, std::string* error);

}  // namespace bps::emulator
