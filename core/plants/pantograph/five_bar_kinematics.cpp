#include "plants/pantograph/five_bar_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace bps {

namespace {

// z component of the planar cross product a x b.
inline double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// a rotated by +90 degrees.
inline Eigen::Vector2d Perpendicular(const Eigen::Vector2d& a) { return {-a.y(), a.x()}; }

inline Eigen::Vector2d Direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

// The intersection of the circles (c1, r1) and (c2, r2) to the left of c1 -> c2 (side = +1) or
// to its right (side = -1). False when they do not meet or the centres coincide.
bool CircleIntersection(const Eigen::Vector2d& c1, double r1, const Eigen::Vector2d& c2, double r2,
                        double side, Eigen::Vector2d* point) {
  const Eigen::Vector2d d = c2 - c1;
  const double distance_sq = d.squaredNorm();
  if (!(distance_sq > 0.0)) return false;  // also rejects NaN
  const double distance = std::sqrt(distance_sq);
  // a: distance from c1 to the chord's foot along d; h: half the chord.
  const double a = (r1 * r1 - r2 * r2 + distance_sq) / (2.0 * distance);
  const double h_sq = r1 * r1 - a * a;
  if (!(h_sq >= 0.0)) return false;
  const double h = std::sqrt(h_sq);
  *point = c1 + (a / distance) * d + (side * h / distance) * Perpendicular(d);
  return true;
}

struct Joints {
  Eigen::Vector2d m1, m2, e1, e2, q;
};

bool SolveJoints(const FiveBarGeometry& g, double q1, double q2, Joints* joints) {
  joints->m1 = {-0.5 * g.base, 0.0};
  joints->m2 = {0.5 * g.base, 0.0};
  joints->e1 = joints->m1 + g.l1 * Direction(q1);
  joints->e2 = joints->m2 + g.l2 * Direction(q2);
  return CircleIntersection(joints->e1, g.l3, joints->e2, g.l4, +1.0, &joints->q);
}

}  // namespace

bool FiveBarForwardKinematics(const FiveBarGeometry& g, double q1, double q2, Eigen::Vector2d* x) {
  Joints joints;
  if (!SolveJoints(g, q1, q2, &joints)) return false;
  *x = joints.q;
  return true;
}

bool FiveBarLinkagePoints(const FiveBarGeometry& g, double q1, double q2, FiveBarPoints* points) {
  Joints joints;
  if (!SolveJoints(g, q1, q2, &joints)) return false;
  *points = {joints.m1, joints.m2, joints.e1, joints.e2, joints.q};
  return true;
}

bool FiveBarInverseKinematics(const FiveBarGeometry& g, const Eigen::Vector2d& x, double* q1,
                              double* q2) {
  const Eigen::Vector2d m1(-0.5 * g.base, 0.0), m2(0.5 * g.base, 0.0);
  Eigen::Vector2d e1, e2;
  // The left elbow to the left of M1 -> Q, the right elbow to the right of M2 -> Q.
  if (!CircleIntersection(m1, g.l1, x, g.l3, +1.0, &e1)) return false;
  if (!CircleIntersection(m2, g.l2, x, g.l4, -1.0, &e2)) return false;
  *q1 = std::atan2(e1.y() - m1.y(), e1.x() - m1.x());
  *q2 = std::atan2(e2.y() - m2.y(), e2.x() - m2.x());
  return true;
}

bool FiveBarDifferentialKinematics(const FiveBarGeometry& g, double q1, double q2, double q1_dot,
                                   double q2_dot, FiveBarDifferential* out) {
  Joints joints;
  if (!SolveJoints(g, q1, q2, &joints)) return false;
  const Eigen::Vector2d u1 = joints.q - joints.e1, u2 = joints.q - joints.e2;
  const Eigen::Vector2d d1 = Direction(q1), d2 = Direction(q2);
  const Eigen::Vector2d de1 = g.l1 * Perpendicular(d1), de2 = g.l2 * Perpendicular(d2);
  Eigen::Matrix2d a;
  a << u1.transpose(), u2.transpose();
  const Eigen::Matrix2d b = Eigen::Vector2d(u1.dot(de1), u2.dot(de2)).asDiagonal();
  // Eigen's fixed-size 2x2 inverse is the closed-form adjugate / determinant: a singular A
  // gives inf/NaN entries, not an exception.
  const Eigen::Matrix2d a_inverse = a.inverse();
  const Eigen::Matrix2d jacobian = a_inverse * b;
  // Differentiate A J = B along the motion: A_dot J + A J_dot = B_dot.
  const Eigen::Vector2d x_dot = jacobian * Eigen::Vector2d(q1_dot, q2_dot);
  const Eigen::Vector2d u1_dot = x_dot - q1_dot * de1, u2_dot = x_dot - q2_dot * de2;
  // d/dt dE_i/dq_i = -l_i q_i_dot (cos q_i, sin q_i).
  const Eigen::Vector2d de1_dot = -g.l1 * q1_dot * d1, de2_dot = -g.l2 * q2_dot * d2;
  Eigen::Matrix2d a_dot;
  a_dot << u1_dot.transpose(), u2_dot.transpose();
  const Eigen::Matrix2d b_dot =
      Eigen::Vector2d(u1_dot.dot(de1) + u1.dot(de1_dot), u2_dot.dot(de2) + u2.dot(de2_dot))
          .asDiagonal();
  out->points = {joints.m1, joints.m2, joints.e1, joints.e2, joints.q};
  out->jacobian = jacobian;
  out->jacobian_dot = a_inverse * (b_dot - a_dot * jacobian);
  return true;
}

Eigen::Matrix2d FiveBarJacobian(const FiveBarGeometry& g, double q1, double q2) {
  FiveBarDifferential differential;
  if (!FiveBarDifferentialKinematics(g, q1, q2, 0.0, 0.0, &differential)) {
    return Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return differential.jacobian;
}

Eigen::Matrix2d FiveBarJacobianDot(const FiveBarGeometry& g, double q1, double q2, double q1_dot,
                                   double q2_dot) {
  FiveBarDifferential differential;
  if (!FiveBarDifferentialKinematics(g, q1, q2, q1_dot, q2_dot, &differential)) {
    return Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return differential.jacobian_dot;
}

double FiveBarConditionSine(const FiveBarGeometry& g, const FiveBarPoints& p) {
  const Eigen::Vector2d u1 = p.end_effector - p.elbow_left, u2 = p.end_effector - p.elbow_right;
  // Signed so that all three are positive in the working mode (the header's sides): a jump
  // across a singularity within one step still shows as a non-positive value.
  const double distal = Cross(u1, u2) / (g.l3 * g.l4);
  const double left = -Cross(p.elbow_left - p.motor_left, u1) / (g.l1 * g.l3);
  const double right = Cross(p.elbow_right - p.motor_right, u2) / (g.l2 * g.l4);
  return std::min({distal, left, right});
}

double FiveBarConditionSine(const FiveBarGeometry& g, double q1, double q2) {
  FiveBarPoints points;
  if (!FiveBarLinkagePoints(g, q1, q2, &points)) return -1.0;
  return FiveBarConditionSine(g, points);
}

bool FiveBarIsParallelogram(const FiveBarGeometry& g) {
  // A relative tolerance far below any machining tolerance: lengths typed twice may differ in
  // the last bits, and the closed form is then still exact to ~1e-12.
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(a); };
  return g.base == 0.0 && same(g.l3, g.l2) && same(g.l4, g.l1);
}

}  // namespace bps
