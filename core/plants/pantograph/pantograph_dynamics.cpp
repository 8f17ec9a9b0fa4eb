#include "plants/pantograph/pantograph_dynamics.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace bps {

namespace {

inline double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

inline Eigen::Vector2d Perpendicular(const Eigen::Vector2d& a) { return {-a.y(), a.x()}; }

}  // namespace

bool FiveBarDynamicsProjected(const FiveBarGeometry& g, const FiveBarMassProperties& m, double q1,
                              double q2, double q1_dot, double q2_dot, Eigen::Matrix2d* mass,
                              Eigen::Vector2d* coriolis) {
  FiveBarDifferential kin;
  if (!FiveBarDifferentialKinematics(g, q1, q2, q1_dot, q2_dot, &kin)) return false;
  const FiveBarPoints& p = kin.points;
  const Eigen::Matrix2d& jacobian = kin.jacobian;
  const Eigen::Vector2d q_dot(q1_dot, q2_dot);
  // Unit vectors along every link, and the distal links' normals.
  const Eigen::Vector2d d1 = (p.elbow_left - p.motor_left) / g.l1;
  const Eigen::Vector2d d2 = (p.elbow_right - p.motor_right) / g.l2;
  const Eigen::Vector2d d3 = (p.end_effector - p.elbow_left) / g.l3;
  const Eigen::Vector2d d4 = (p.end_effector - p.elbow_right) / g.l4;
  const Eigen::Vector2d n3 = Perpendicular(d3), n4 = Perpendicular(d4);

  // G: p_dot = G q_dot. The distal angle rates follow from Q_dot - E_i_dot = l q_dist_dot n.
  // E1_dot = l1 q1_dot n1 with n1 . n3 = d1 . d3 = cos(q1 - q3).
  const double cos13 = d1.dot(d3), cos24 = d2.dot(d4);
  Eigen::Matrix<double, 4, 2> projection;
  projection.row(0) << 1.0, 0.0;
  projection.row(1) << 0.0, 1.0;
  projection.row(2) = (n3.transpose() * jacobian) / g.l3;
  projection(2, 0) -= g.l1 * cos13 / g.l3;
  projection.row(3) = (n4.transpose() * jacobian) / g.l4;
  projection(3, 1) -= g.l2 * cos24 / g.l4;
  const double q3_dot = projection.row(2).dot(q_dot);
  const double q4_dot = projection.row(3).dot(q_dot);

  // G_dot q_dot: the distal angular accelerations when q_dd = 0. Then Q_dd = J_dot q_dot and
  // E1_dd = -l1 q1_dot^2 d1, and Q_dd - E1_dd = l3 q3_dd n3 - l3 q3_dot^2 d3.
  const Eigen::Vector2d x_dd = kin.jacobian_dot * q_dot;
  Eigen::Vector4d projection_dot_q_dot;
  projection_dot_q_dot << 0.0, 0.0, n3.dot(x_dd + g.l1 * q1_dot * q1_dot * d1) / g.l3,
      n4.dot(x_dd + g.l2 * q2_dot * q2_dot * d2) / g.l4;

  // The open tree's mass matrix and Coriolis vector in p (header comment).
  const double k13 = m.distal_mass_left * m.distal_com_left * g.l1;
  const double k24 = m.distal_mass_right * m.distal_com_right * g.l2;
  const double sin13 = Cross(d3, d1), sin24 = Cross(d4, d2);  // sin(q1 - q3), sin(q2 - q4)
  Eigen::Matrix4d tree = Eigen::Matrix4d::Zero();
  tree(0, 0) = m.proximal_inertia_left + m.distal_mass_left * g.l1 * g.l1;
  tree(1, 1) = m.proximal_inertia_right + m.distal_mass_right * g.l2 * g.l2;
  tree(2, 2) = m.distal_inertia_left + m.distal_mass_left * m.distal_com_left * m.distal_com_left;
  tree(3, 3) =
      m.distal_inertia_right + m.distal_mass_right * m.distal_com_right * m.distal_com_right;
  tree(0, 2) = tree(2, 0) = k13 * cos13;
  tree(1, 3) = tree(3, 1) = k24 * cos24;
  const Eigen::Vector4d tree_coriolis(k13 * sin13 * q3_dot * q3_dot, k24 * sin24 * q4_dot * q4_dot,
                                      -k13 * sin13 * q1_dot * q1_dot,
                                      -k24 * sin24 * q2_dot * q2_dot);

  const double me = m.end_effector_mass;
  *mass = projection.transpose() * tree * projection + me * jacobian.transpose() * jacobian;
  *coriolis = projection.transpose() * (tree * projection_dot_q_dot + tree_coriolis) +
              me * jacobian.transpose() * x_dd;
  return true;
}

Eigen::Matrix2d FiveBarMassMatrixProjected(const FiveBarGeometry& g, const FiveBarMassProperties& m,
                                           double q1, double q2) {
  Eigen::Matrix2d mass;
  Eigen::Vector2d coriolis;
  if (!FiveBarDynamicsProjected(g, m, q1, q2, 0.0, 0.0, &mass, &coriolis)) {
    return Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return mass;
}

Eigen::Vector2d FiveBarCoriolisProjected(const FiveBarGeometry& g, const FiveBarMassProperties& m,
                                         double q1, double q2, double q1_dot, double q2_dot) {
  Eigen::Matrix2d mass;
  Eigen::Vector2d coriolis;
  if (!FiveBarDynamicsProjected(g, m, q1, q2, q1_dot, q2_dot, &mass, &coriolis)) {
    return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return coriolis;
}

ParallelogramDynamics ParallelogramDynamics::From(const FiveBarGeometry& g,
                                                  const FiveBarMassProperties& m) {
  const double m3 = m.distal_mass_left, m4 = m.distal_mass_right, me = m.end_effector_mass;
  const double r3 = m.distal_com_left, r4 = m.distal_com_right;
  ParallelogramDynamics d;
  d.a = m.proximal_inertia_left + (m3 + me) * g.l1 * g.l1 + m.distal_inertia_right + m4 * r4 * r4;
  d.b = m.proximal_inertia_right + (m4 + me) * g.l2 * g.l2 + m.distal_inertia_left + m3 * r3 * r3;
  d.k = m3 * r3 * g.l1 + m4 * r4 * g.l2 + me * g.l1 * g.l2;
  return d;
}

Eigen::Matrix2d ParallelogramDynamics::MassMatrix(double q1, double q2) const {
  const double coupling = k * std::cos(q1 - q2);
  Eigen::Matrix2d mass;
  mass << a, coupling, coupling, b;
  return mass;
}

Eigen::Vector2d ParallelogramDynamics::Coriolis(double q1, double q2, double q1_dot,
                                                double q2_dot) const {
  const double s = k * std::sin(q1 - q2);
  return {s * q2_dot * q2_dot, -s * q1_dot * q1_dot};
}

}  // namespace bps
