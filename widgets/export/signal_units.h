#pragma once
/// SI units of the plants' signals, for axis titles and CSV column names (issue 5: "units in
/// the column names"). The core works in SI (SPEC.md 3) and every plant says its units
/// (Plant::state_units, action_units, OutputSignals): PlantSignalUnit and the overloads taking
/// a unit use that, and are what new code should call.
///
/// The name-only functions are the fallback for callers that have a name and no plant (a
/// time-response plot given no units); they read the unit off the
/// name by these conventions, and a plant's own unit supersedes them (the pantograph's a_x is
/// "" here, m/s^2 or N from the plant). Base names: phi, phi_*, theta, theta_*, q1, q2, ...
/// -> rad; p, x, y, e_x, e_y, e_* -> m; a -> N (the cart-pole force); t -> s. A suffix "_dot" divides by s ("phi_dot" -> rad/s),
/// "_ddot" by s^2. Anything else (e.g. "s1" of the linear-Gaussian plant, "reward") has no
/// unit and keeps its bare name: a unit that is not known is not guessed.

#include <QString>

#include "rollout/plant.h"

namespace bps::widgets {

/// The unit the plant gives for its state, action or output signal `name`; "" when the plant
/// has no signal of that name or gives it no unit.
QString PlantSignalUnit(const bps::Plant& plant, const QString& name);

/// UnitColumnName with the unit given (e.g. by the plant): "tau1", "N m" -> "tau1_N_m",
/// "a_x", "m/s^2" -> "a_x_m_per_s2"; the bare name when `unit` is empty.
QString UnitColumnName(const QString& name, const QString& unit);

/// SignalLabel with the unit given: "tau1 [N m]", or the bare name when `unit` is empty.
QString SignalLabel(const QString& name, const QString& unit);

/// "rad", "m/s", "rad/s^2", "N", "s", or "" when unknown.
QString SignalUnit(const QString& name);

/// The CSV column name: name + "_" + unit with "/" spelled "_per_" and "^2" as "2", e.g.
/// "phi" -> "phi_rad", "p_dot" -> "p_dot_m_per_s", "t" -> "t_s"; the bare name when unknown.
QString UnitColumnName(const QString& name);

/// An axis or legend label, "phi [rad]", or the bare name when unknown.
QString SignalLabel(const QString& name);

}  // namespace bps::widgets
