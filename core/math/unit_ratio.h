#pragma once
/// The unit of a ratio of two units, written as a person writes it (issue 14: the unit of a
/// gain from a state in unit U to an action in unit A is A/U):
///   UnitRatio("N", "rad")     -> "N/rad"
///   UnitRatio("N", "rad/s")   -> "N s/rad"
///   UnitRatio("N", "m/s")     -> "N s/m"
///   UnitRatio("m/s^2", "m")   -> "1/s^2"
///   UnitRatio("m/s^2", "m/s") -> "1/s"
///   UnitRatio("N m", "rad/s") -> "N m s/rad"
///   UnitRatio("rad", "rad")   -> ""          (a pure number)
/// Units are products of symbols separated by spaces, each with an optional integer power
/// ("s^2"), and at most one "/" with the denominator's symbols after it ("N m s/rad",
/// "1/s^2"); equal symbols cancel, symbols keep the order they first appear in. An empty unit
/// is a pure number (Plant::state_units' "" for a number or a unit the plant cannot say):
/// UnitRatio("N", "") -> "N", UnitRatio("", "") -> "", UnitRatio("", "rad") -> "1/rad".
/// A unit that does not parse as above (two slashes, "m^x") is kept as one opaque symbol,
/// never an error: UnitRatio("a/b/c", "s") -> "(a/b/c)/s".

#include <string>

namespace bps {

std::string UnitRatio(const std::string& numerator, const std::string& denominator);

}  // namespace bps
