#pragma once
/// SI units of the plants' signals by name, for axis titles and CSV column names (issue 5:
/// "units in the column names"). The core works in SI (SPEC.md 3); names follow the plants'
/// state_names() / action_names().
///
/// Base names: phi, phi_*, theta, theta_*, q1, q2, ... -> rad; p, x, y, e_x, e_y, e_* -> m;
/// a -> N (the cart-pole force); t -> s. A suffix "_dot" divides by s ("phi_dot" -> rad/s),
/// "_ddot" by s^2. Anything else (e.g. "s1" of the linear-Gaussian plant, "reward") has no
/// unit and keeps its bare name: a unit that is not known is not guessed.

#include <QString>

namespace bps::widgets {

/// "rad", "m/s", "rad/s^2", "N", "s", or "" when unknown.
QString SignalUnit(const QString& name);

/// The CSV column name: name + "_" + unit with "/" spelled "_per_" and "^2" as "2", e.g.
/// "phi" -> "phi_rad", "p_dot" -> "p_dot_m_per_s", "t" -> "t_s"; the bare name when unknown.
QString UnitColumnName(const QString& name);

/// An axis or legend label, "phi [rad]", or the bare name when unknown.
QString SignalLabel(const QString& name);

}  // namespace bps::widgets
