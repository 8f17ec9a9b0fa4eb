#include "figures/display_unit.h"

#include <numbers>

namespace bps {

DisplayUnit DisplayUnitOf(const std::string& si_unit, const std::string& plant_type) {
  constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
  if (si_unit == "rad") return {"deg", kDegreesPerRadian};
  if (si_unit == "rad/s") return {"deg/s", kDegreesPerRadian};
  if (si_unit == "rad/s^2") return {"deg/s^2", kDegreesPerRadian};
  if (plant_type == "pantograph") {
    constexpr double kMillimetresPerMetre = 1000.0;
    if (si_unit == "m") return {"mm", kMillimetresPerMetre};
    if (si_unit == "m/s") return {"mm/s", kMillimetresPerMetre};
    if (si_unit == "m/s^2") return {"mm/s^2", kMillimetresPerMetre};
  }
  return {si_unit, 1.0};
}

std::string AxisLabel(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

}  // namespace bps
