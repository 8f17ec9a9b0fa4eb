#pragma once
/// Rigid-body dynamics of the five-bar linkage reduced to its actuated joints q = (q1, q2):
///
///   M_a(q) q_dd + c(q, q_dot) = tau          (horizontal plane: no gravity)
///
/// (viscous friction and torque limits are the plant's business, pantograph.h).
///
/// General five-bar (the constraint projection): take the absolute angles of all four links,
/// p = (q1, q2, q3, q4), q3 and q4 those of the distal links l3 and l4. As an open tree (the
/// loop cut at Q) its kinetic energy is T = 1/2 p_dot^T M(p) p_dot with
///
///   M11 = I1 + m3 l1^2,  M33 = I3c + m3 r3^2,  M13 = m3 r3 l1 cos(q1 - q3)   (left arm)
///   M22 = I2 + m4 l2^2,  M44 = I4c + m4 r4^2,  M24 = m4 r4 l2 cos(q2 - q4)   (right arm)
///
/// and Coriolis terms h1 = M13' q3_dot^2, h3 = -M13' q1_dot^2 (M13' = m3 r3 l1 sin(q1 - q3);
/// likewise on the right). The closure E1 + l3 (cos q3, sin q3) = Q = E2 + l4 (cos q4, sin q4)
/// makes p = p(q), p_dot = G(q) q_dot with G's last rows from the Jacobian of
/// five_bar_kinematics.h; projecting the tree's equations M p_dd + h = (tau, 0, 0) + A^T lambda
/// onto G (G^T A^T = 0) gives
///
///   M_a = G^T M G + m_e J^T J,   c = G^T (M G_dot q_dot + h) + m_e J^T J_dot q_dot,
///
/// m_e a point mass at Q (handle and bearing). I1, I2 are the proximal links' inertias about
/// their motor axes (reflected motor inertia included); I3c, I4c the distal links' about their
/// centres of mass, which lie r3, r4 from the elbows.
///
/// Parallelogram (base 0, l3 = l2, l4 = l1; the thesis' equal links): q3 = q2 and q4 = q1, and
///
///   M_a = [[A, k cos(q1 - q2)], [k cos(q1 - q2), B]],   c = k sin(q1 - q2) (q2_dot^2, -q1_dot^2)
///   A = I1 + (m3 + m_e) l1^2 + I4c + m4 r4^2,   B = I2 + (m4 + m_e) l2^2 + I3c + m3 r3^2,
///   k = m3 r3 l1 + m4 r4 l2 + m_e l1 l2.

#include <Eigen/Core>

#include "plants/pantograph/five_bar_kinematics.h"

namespace bps {

/// Mass properties of the linkage (kg, m, kg m^2).
struct FiveBarMassProperties {
  double proximal_inertia_left = 0.0;   ///< I1: link l1 and its motor about the motor axis
  double proximal_inertia_right = 0.0;  ///< I2: link l2 and its motor about the motor axis
  double distal_mass_left = 0.0;        ///< m3 (link l3)
  double distal_mass_right = 0.0;       ///< m4 (link l4)
  double distal_com_left = 0.0;         ///< r3: centre of mass of l3 from the left elbow
  double distal_com_right = 0.0;        ///< r4: centre of mass of l4 from the right elbow
  double distal_inertia_left = 0.0;     ///< I3c: l3 about its centre of mass
  double distal_inertia_right = 0.0;    ///< I4c: l4 about its centre of mass
  double end_effector_mass = 0.0;       ///< m_e: point mass at Q
};

/// M_a(q) by the constraint projection (any geometry). NaN where FK fails; ill-conditioned
/// near the singularities of five_bar_kinematics.h.
Eigen::Matrix2d FiveBarMassMatrixProjected(const FiveBarGeometry& g, const FiveBarMassProperties& m,
                                           double q1, double q2);

/// c(q, q_dot) by the constraint projection (any geometry), N m.
Eigen::Vector2d FiveBarCoriolisProjected(const FiveBarGeometry& g, const FiveBarMassProperties& m,
                                         double q1, double q2, double q1_dot, double q2_dot);

/// Both at once (one kinematics solve); false when FK fails.
bool FiveBarDynamicsProjected(const FiveBarGeometry& g, const FiveBarMassProperties& m, double q1,
                              double q2, double q1_dot, double q2_dot, Eigen::Matrix2d* mass,
                              Eigen::Vector2d* coriolis);

/// The constants A, B, k of the parallelogram closed form (header comment).
struct ParallelogramDynamics {
  double a = 0.0;  ///< M_a(0, 0), kg m^2
  double b = 0.0;  ///< M_a(1, 1), kg m^2
  double k = 0.0;  ///< coupling: M_a(0, 1) = k cos(q1 - q2), kg m^2

  /// Requires FiveBarIsParallelogram(g) (not checked here).
  static ParallelogramDynamics From(const FiveBarGeometry& g, const FiveBarMassProperties& m);

  Eigen::Matrix2d MassMatrix(double q1, double q2) const;
  Eigen::Vector2d Coriolis(double q1, double q2, double q1_dot, double q2_dot) const;
};

}  // namespace bps
