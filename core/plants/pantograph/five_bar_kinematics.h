#pragma once
/// Kinematics of the planar five-bar linkage (the pantograph of thesis 5.3.2 and chapter 6).
///
/// Two motors sit on the x axis at M1 = (-base/2, 0) (left) and M2 = (+base/2, 0) (right). The
/// proximal links l1 (left, angle q1) and l2 (right, angle q2) end at the elbows
///
///   E1 = M1 + l1 (cos q1, sin q1),   E2 = M2 + l2 (cos q2, sin q2),
///
/// and the distal links l3 (from E1) and l4 (from E2) meet at the end effector Q = (x, y). Angles
/// are measured from the +x axis, counter-clockwise (rad); lengths are in metres. With the default
/// geometry (all links L = 0.22514 m, base 0) the home q1 = 5 pi/6, q2 = pi/6 puts Q at the
/// thesis' centre of workspace cw = (0, L) and J(home) = L [[-1/2, -1/2], [-sqrt(3)/2, sqrt(3)/2]].
///
/// Working mode (the one that contains home): Q lies to the left of the directed line E1 -> E2
/// ("above" the elbows when E1 is left of E2), the left elbow lies to the left of M1 -> Q and the
/// right elbow to the right of M2 -> Q. Forward and inverse kinematics both pick this mode.
///
/// Velocity: the distal links keep their lengths, |Q - E_i| = const, so with u1 = Q - E1 and
/// u2 = Q - E2 the velocity obeys A x_dot = B q_dot, A = [u1^T; u2^T], B = diag(u1 . dE1/dq1,
/// u2 . dE2/dq2), and J = A^-1 B. A is singular when the distal links are collinear (Q's position
/// is then lost); B loses rank when a proximal link is collinear with its distal link (the
/// workspace boundary). FiveBarConditionSine measures the distance from both.

#include <Eigen/Core>

namespace bps {

/// Link lengths (m). Motors at (-base/2, 0) and (+base/2, 0); q measured from the +x axis,
/// counter-clockwise (rad). Defaults: the thesis pantograph, all links 225.14 mm, base 0.
struct FiveBarGeometry {
  double l1 = 0.22514;  ///< left proximal link (driven by motor 1, angle q1)
  double l2 = 0.22514;  ///< right proximal link (driven by motor 2, angle q2)
  double l3 = 0.22514;  ///< left distal link, from the left elbow to Q
  double l4 = 0.22514;  ///< right distal link, from the right elbow to Q
  double base = 0.0;    ///< distance between the motor axes
};

/// Every joint of the linkage (m), for drawings and for tests.
struct FiveBarPoints {
  Eigen::Vector2d motor_left, motor_right, elbow_left, elbow_right, end_effector;
};

/// Closed-form FK (the upper assembly mode, y above the elbows' midpoint line); false if the
/// distal links cannot meet (|elbow_right - elbow_left| > l3 + l4, or degenerate), and then *x
/// is left unchanged.
bool FiveBarForwardKinematics(const FiveBarGeometry& g, double q1, double q2, Eigen::Vector2d* x);

/// All joints, for drawings (false as above, *points unchanged).
bool FiveBarLinkagePoints(const FiveBarGeometry& g, double q1, double q2, FiveBarPoints* points);

/// Closed-form IK (the working mode containing home: left elbow out to the left, right to the
/// right). Angles are returned in (-pi, pi]. False if x is out of reach of either arm.
bool FiveBarInverseKinematics(const FiveBarGeometry& g, const Eigen::Vector2d& x, double* q1,
                              double* q2);

/// x_dot = J(q) q_dot (m/s from rad/s). At a singular configuration the entries are infinite
/// or NaN (no exception; NaN when FK fails): guard with FiveBarConditionSine first. tau = J^T F
/// maps a task force F (N) to joint torques (N m).
Eigen::Matrix2d FiveBarJacobian(const FiveBarGeometry& g, double q1, double q2);

/// dJ/dt along the motion q_dot: x_dd = J q_dd + J_dot q_dot.
Eigen::Matrix2d FiveBarJacobianDot(const FiveBarGeometry& g, double q1, double q2, double q1_dot,
                                   double q2_dot);

/// Everything the dynamics need at (q, q_dot), computed once: the joints, J and J_dot.
struct FiveBarDifferential {
  FiveBarPoints points;
  Eigen::Matrix2d jacobian;      ///< J(q)
  Eigen::Matrix2d jacobian_dot;  ///< dJ/dt along q_dot
};

/// Fills *out (false, *out unchanged, when FK fails). FiveBarJacobian and FiveBarJacobianDot
/// are this function's parts; NaN entries (not false) at a singular configuration.
bool FiveBarDifferentialKinematics(const FiveBarGeometry& g, double q1, double q2, double q1_dot,
                                   double q2_dot, FiveBarDifferential* out);

/// Distance from the singularities as a sine: the smallest of the sine of the angle between the
/// distal links and the sines of the angles between each proximal link and its distal link,
/// signed to be positive in the working mode (so at most 1). It is 0 at a singularity, negative
/// in another working mode, and -1 when FK fails. For a parallelogram (the default) all three
/// equal sin(q1 - q2), which vanishes at |Q| -> 0 and |Q| -> 2L.
double FiveBarConditionSine(const FiveBarGeometry& g, double q1, double q2);
/// The same from joints already solved (FiveBarLinkagePoints), without solving FK again.
double FiveBarConditionSine(const FiveBarGeometry& g, const FiveBarPoints& points);

/// True when the linkage is a parallelogram with both motors on one axis (base 0, l3 = l2,
/// l4 = l1; the thesis' equal links are one): then Q = E1 + E2 in the working mode, the left
/// distal link stays parallel to the right proximal link and vice versa, and the dynamics have
/// a closed form (pantograph_dynamics.h).
bool FiveBarIsParallelogram(const FiveBarGeometry& g);

}  // namespace bps
