#pragma once
/// The unit a person reads a signal in (issue 14): the core stores and exports SI (SPEC.md 3);
/// plots show degrees for angles, millimetres for the pantograph's positions and errors (its
/// workspace is a few centimetres, its errors tenths of a millimetre), N m for torques.
/// Display value = SI value * scale.

#include <string>

namespace bps {

struct DisplayUnit {
  std::string unit;    ///< as shown, "deg", "mm", "N m"; "" for a pure number
  double scale = 1.0;  ///< display value = SI value * scale
};

/// The display unit of a signal whose SI unit is `si_unit` on the plant `plant_type` (the
/// experiment's plant type, "cart_pole", "pantograph", ...):
///   rad -> deg, rad/s -> deg/s, rad/s^2 -> deg/s^2 (every plant);
///   m -> mm, m/s -> mm/s, m/s^2 -> mm/s^2 on the pantograph (elsewhere metres stay);
///   everything else (N, N m, "", units not listed) is shown as it is stored.
DisplayUnit DisplayUnitOf(const std::string& si_unit, const std::string& plant_type);

/// "name [unit]", or the bare name for an empty unit.
std::string AxisLabel(const std::string& name, const std::string& unit);

}  // namespace bps
