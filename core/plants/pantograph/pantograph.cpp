#include "plants/pantograph/pantograph.h"

#include <cmath>
#include <limits>

namespace bps {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Clamps to [-limit, limit]; NaN stays NaN (so a NaN action ends the episode as a failure).
inline double Saturate(double x, double limit) {
  return x > limit ? limit : (x < -limit ? -limit : x);
}

// x = M^-1 r for a 2x2 matrix by Cramer's rule (M_a is symmetric positive definite).
inline Eigen::Vector2d Solve2(const Eigen::Matrix2d& m, const Eigen::Vector2d& r) {
  const double inverse_det = 1.0 / (m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0));
  return {(m(1, 1) * r.x() - m(0, 1) * r.y()) * inverse_det,
          (m(0, 0) * r.y() - m(1, 0) * r.x()) * inverse_det};
}

// M_a and c of the parallelogram closed form from cos and sin of q1 - q2.
inline void ClosedForm(const ParallelogramDynamics& d, double cos_difference, double sin_difference,
                       double q1_dot, double q2_dot, Eigen::Matrix2d* mass,
                       Eigen::Vector2d* coriolis) {
  const double coupling_cos = d.k * cos_difference, coupling_sin = d.k * sin_difference;
  *mass << d.a, coupling_cos, coupling_cos, d.b;
  *coriolis << coupling_sin * q2_dot * q2_dot, -coupling_sin * q1_dot * q1_dot;
}

}  // namespace

PantographPlant::PantographPlant(PantographParameters parameters)
    : parameters_(parameters),
      reference_(parameters_.Reference()),
      plant_mass_(parameters_.MassProperties(1.0)),
      model_mass_(parameters_.MassProperties(parameters_.model_mass_scale)),
      model_friction_(parameters_.joint_friction * parameters_.model_friction_scale),
      parallelogram_(FiveBarIsParallelogram(parameters_.geometry)) {
  if (parallelogram_) {
    plant_closed_form_ = ParallelogramDynamics::From(parameters_.geometry, plant_mass_);
    model_closed_form_ = ParallelogramDynamics::From(parameters_.geometry, model_mass_);
  }
  double q1 = kNaN, q2 = kNaN;
  if (!FiveBarInverseKinematics(parameters_.geometry, reference_.Evaluate(0.0).position, &q1,
                                &q2)) {
    q1 = q2 = kNaN;  // an unreachable start: every state is then a failure
  }
  home_ = {q1, q2};
}

std::vector<std::string> PantographPlant::state_names() const {
  return {"e_x", "e_y", "e_x_dot", "e_y_dot", "q1", "q2", "q1_dot", "q2_dot", "t"};
}

std::vector<std::string> PantographPlant::action_names() const { return {"a_x", "a_y"}; }

std::vector<std::string> PantographPlant::state_units() const {
  return {"m", "m", "m/s", "m/s", "rad", "rad", "rad/s", "rad/s", "s"};
}

std::vector<std::string> PantographPlant::action_units() const {
  const char* unit =
      parameters_.control_law == PantographControlLaw::kPlainPd ? "N" : "m/s^2";
  return {unit, unit};
}

PlantTask PantographPlant::task() const {
  PlantTask task;
  task.reported_signals = {"e_x", "e_y"};
  // Thesis Fig. 6.5: the tracking errors and the motor torques that make them.
  task.time_response_signals = {"e_x", "e_y", "tau1", "tau2"};
  task.tracking = PlanarTracking{kEx, kEy, kX, kY, kXRef, kYRef};
  return task;
}

std::vector<SignalInfo> PantographPlant::OutputSignals() const {
  return {{"tau1", "N m"}, {"tau2", "N m"}, {"x", "m"},
          {"y", "m"},      {"x_ref", "m"},  {"y_ref", "m"}};
}

void PantographPlant::Outputs(const double* s, const double* a, double* out) const {
  const Pose pose = PoseAt(s[kQ1], s[kQ2]);
  const Eigen::Vector2d tau = TorqueAt(s, a, pose);
  const Eigen::Vector2d reference = reference_.Evaluate(s[kTime]).position;
  out[kTau1] = tau.x();
  out[kTau2] = tau.y();
  out[kX] = pose.x.x();
  out[kY] = pose.x.y();
  out[kXRef] = reference.x();
  out[kYRef] = reference.y();
}

void PantographPlant::Dynamics(bool model, double q1, double q2, double q1_dot, double q2_dot,
                               Eigen::Matrix2d* mass, Eigen::Vector2d* coriolis) const {
  if (parallelogram_) {
    const double difference = q1 - q2;
    ClosedForm(model ? model_closed_form_ : plant_closed_form_, std::cos(difference),
               std::sin(difference), q1_dot, q2_dot, mass, coriolis);
    return;
  }
  if (!FiveBarDynamicsProjected(parameters_.geometry, model ? model_mass_ : plant_mass_, q1, q2,
                                q1_dot, q2_dot, mass, coriolis)) {
    *mass = Eigen::Matrix2d::Constant(kNaN);
    *coriolis = Eigen::Vector2d::Constant(kNaN);
  }
}

PantographPlant::Pose PantographPlant::PoseAt(double q1, double q2) const {
  const FiveBarGeometry& g = parameters_.geometry;
  Pose pose;
  if (parallelogram_) {
    // Q = E1 + E2, J = [dE1/dq1, dE2/dq2], condition sin(q1 - q2) (five_bar_kinematics.h);
    // the angle-difference identities save two more sines.
    const double c1 = std::cos(q1), s1 = std::sin(q1), c2 = std::cos(q2), s2 = std::sin(q2);
    pose.x << g.l1 * c1 + g.l2 * c2, g.l1 * s1 + g.l2 * s2;
    pose.jacobian << -g.l1 * s1, -g.l2 * s2, g.l1 * c1, g.l2 * c2;
    pose.cos_difference = c1 * c2 + s1 * s2;
    pose.sin_difference = s1 * c2 - c1 * s2;
    pose.condition = pose.sin_difference;
    return pose;
  }
  FiveBarDifferential kin;
  if (!FiveBarDifferentialKinematics(g, q1, q2, 0.0, 0.0, &kin)) {
    pose.x = Eigen::Vector2d::Constant(kNaN);
    pose.jacobian = Eigen::Matrix2d::Constant(kNaN);
    return pose;
  }
  pose.x = kin.points.end_effector;
  pose.jacobian = kin.jacobian;
  pose.condition = FiveBarConditionSine(g, kin.points);
  return pose;
}

Eigen::Vector2d PantographPlant::TorqueAt(const double* s, const double* a,
                                          const Pose& pose) const {
  const double q1 = s[kQ1], q2 = s[kQ2], q1_dot = s[kQ1Dot], q2_dot = s[kQ2Dot];
  const Eigen::Vector2d action(a[0], a[1]);
  const Eigen::Vector2d q_dot(q1_dot, q2_dot);
  const Eigen::Matrix2d& jacobian = pose.jacobian;
  Eigen::Vector2d tau;
  if (parameters_.control_law == PantographControlLaw::kPlainPd) {
    tau = jacobian.transpose() * action;
  } else {
    // tau = M_m J^-1 (x_ref_dd + a - J_dot q_dot) + c_m + b_m q_dot.
    Eigen::Vector2d jacobian_dot_q_dot;
    Eigen::Matrix2d mass;
    Eigen::Vector2d coriolis;
    if (parallelogram_) {
      // J_dot q_dot = -(l1 q1_dot^2 (cos q1, sin q1) + l2 q2_dot^2 (cos q2, sin q2)): J's
      // columns turned back by 90 degrees.
      const double w1_sq = q1_dot * q1_dot, w2_sq = q2_dot * q2_dot;
      jacobian_dot_q_dot << -(w1_sq * jacobian(1, 0) + w2_sq * jacobian(1, 1)),
          w1_sq * jacobian(0, 0) + w2_sq * jacobian(0, 1);
      ClosedForm(model_closed_form_, pose.cos_difference, pose.sin_difference, q1_dot, q2_dot,
                 &mass, &coriolis);
    } else {
      jacobian_dot_q_dot = FiveBarJacobianDot(parameters_.geometry, q1, q2, q1_dot, q2_dot) * q_dot;
      Dynamics(true, q1, q2, q1_dot, q2_dot, &mass, &coriolis);
    }
    const Eigen::Vector2d commanded =
        reference_.Evaluate(s[kTime]).acceleration + action - jacobian_dot_q_dot;
    tau = mass * Solve2(jacobian, commanded) + coriolis + model_friction_ * q_dot;
  }
  const double limit = parameters_.torque_limit;
  return {Saturate(tau.x(), limit), Saturate(tau.y(), limit)};
}

Eigen::Vector2d PantographPlant::JointTorque(const double* s, const double* a) const {
  return TorqueAt(s, a, PoseAt(s[kQ1], s[kQ2]));
}

Eigen::Vector2d PantographPlant::JointAcceleration(double q1, double q2, double q1_dot,
                                                   double q2_dot,
                                                   const Eigen::Vector2d& tau) const {
  Eigen::Matrix2d mass;
  Eigen::Vector2d coriolis;
  Dynamics(false, q1, q2, q1_dot, q2_dot, &mass, &coriolis);
  const Eigen::Vector2d q_dot(q1_dot, q2_dot);
  return Solve2(mass, tau - coriolis - parameters_.joint_friction * q_dot);
}

bool PantographPlant::Step(const double* s, const double* a, double* s_next, Rng&) const {
  const double h = parameters_.dt;
  const double b = parameters_.joint_friction;
  const Eigen::Vector2d q(s[kQ1], s[kQ2]), w(s[kQ1Dot], s[kQ2Dot]);
  // The torque is computed once from the sampled state and held (zero-order hold).
  const Pose start = PoseAt(q.x(), q.y());
  const Eigen::Vector2d tau = TorqueAt(s, a, start);
  // Classical RK4 on (q, q_dot) with fixed-size vectors (no heap). The first stage reuses the
  // start pose's cos and sin of q1 - q2.
  auto acceleration = [&](const Eigen::Vector2d& angles, const Eigen::Vector2d& rates,
                          const Pose* pose) -> Eigen::Vector2d {
    if (!parallelogram_)
      return JointAcceleration(angles.x(), angles.y(), rates.x(), rates.y(), tau);
    const double difference = angles.x() - angles.y();
    Eigen::Matrix2d mass;
    Eigen::Vector2d coriolis;
    ClosedForm(plant_closed_form_, pose ? pose->cos_difference : std::cos(difference),
               pose ? pose->sin_difference : std::sin(difference), rates.x(), rates.y(), &mass,
               &coriolis);
    return Solve2(mass, tau - coriolis - b * rates);
  };
  const Eigen::Vector2d k1q = w, k1w = acceleration(q, w, &start);
  const Eigen::Vector2d k2q = w + 0.5 * h * k1w;
  const Eigen::Vector2d k2w = acceleration(q + 0.5 * h * k1q, k2q, nullptr);
  const Eigen::Vector2d k3q = w + 0.5 * h * k2w;
  const Eigen::Vector2d k3w = acceleration(q + 0.5 * h * k2q, k3q, nullptr);
  const Eigen::Vector2d k4q = w + h * k3w;
  const Eigen::Vector2d k4w = acceleration(q + h * k3q, k4q, nullptr);
  const double sixth = h / 6.0;
  const Eigen::Vector2d q_next = q + sixth * (k1q + 2.0 * (k2q + k3q) + k4q);
  const Eigen::Vector2d w_next = w + sixth * (k1w + 2.0 * (k2w + k3w) + k4w);
  // One pose at the new state serves the error and the failure test.
  const Pose end = PoseAt(q_next.x(), q_next.y());
  FillState(end, q_next.x(), q_next.y(), w_next.x(), w_next.y(), s[kTime] + h, s_next);
  return !FailsAt(s_next, end);
}

void PantographPlant::StepBatch(const double* s, const double* a, int count, double* s_next,
                                Rng& rng) const {
  // Gathers each particle into stack arrays (the default would allocate per call).
  for (int i = 0; i < count; ++i) {
    double one_s[kStateDim], one_a[kActionDim], one_next[kStateDim];
    for (int k = 0; k < kStateDim; ++k) one_s[k] = s[k * count + i];
    for (int j = 0; j < kActionDim; ++j) one_a[j] = a[j * count + i];
    Step(one_s, one_a, one_next, rng);
    for (int k = 0; k < kStateDim; ++k) s_next[k * count + i] = one_next[k];
  }
}

void PantographPlant::FillState(const Pose& pose, double q1, double q2, double q1_dot,
                                double q2_dot, double t, double* s) const {
  const Eigen::Vector2d x_dot = pose.jacobian * Eigen::Vector2d(q1_dot, q2_dot);
  const ReferencePoint reference = reference_.Evaluate(t);
  s[kEx] = reference.position.x() - pose.x.x();
  s[kEy] = reference.position.y() - pose.x.y();
  s[kExDot] = reference.velocity.x() - x_dot.x();
  s[kEyDot] = reference.velocity.y() - x_dot.y();
  s[kQ1] = q1;
  s[kQ2] = q2;
  s[kQ1Dot] = q1_dot;
  s[kQ2Dot] = q2_dot;
  s[kTime] = t;
}

void PantographPlant::MakeState(double q1, double q2, double q1_dot, double q2_dot, double t,
                                double* s) const {
  FillState(PoseAt(q1, q2), q1, q2, q1_dot, q2_dot, t, s);
}

void PantographPlant::SampleInitialState(double* s, Rng&) const {
  MakeState(home_.x(), home_.y(), 0.0, 0.0, 0.0, s);
}

void PantographPlant::InitialStateFromNormals(const double*, double* s) const {
  MakeState(home_.x(), home_.y(), 0.0, 0.0, 0.0, s);
}

bool PantographPlant::FailsAt(const double* s, const Pose& pose) const {
  const PantographParameters& p = parameters_;
  // Combined without short-circuit branches; NaN fails every comparison, so a NaN anywhere
  // (state, pose or condition) counts as a failure.
  bool finite = true;
  for (int k = 0; k < kStateDim; ++k) finite &= std::isfinite(s[k]);
  const bool inside = (pose.x.x() >= p.workspace_x_min) & (pose.x.x() <= p.workspace_x_max) &
                      (pose.x.y() >= p.workspace_y_min) & (pose.x.y() <= p.workspace_y_max);
  return !(finite & inside & (pose.condition > p.singularity_margin));
}

bool PantographPlant::IsFailure(const double* s) const {
  return FailsAt(s, PoseAt(s[kQ1], s[kQ2]));
}

void PantographPlant::IsFailureBatch(const double* s, int count, char* failed) const {
  for (int i = 0; i < count; ++i) {
    double one_s[kStateDim];
    for (int k = 0; k < kStateDim; ++k) one_s[k] = s[k * count + i];
    failed[i] = IsFailure(one_s) ? 1 : 0;
  }
}

Eigen::Vector2d PantographPlant::EndEffector(const double* s) const {
  return PoseAt(s[kQ1], s[kQ2]).x;
}

Eigen::Vector2d PantographPlant::EndEffectorVelocity(const double* s) const {
  return PoseAt(s[kQ1], s[kQ2]).jacobian * Eigen::Vector2d(s[kQ1Dot], s[kQ2Dot]);
}

Eigen::Matrix2d PantographPlant::MassMatrix(double q1, double q2) const {
  Eigen::Matrix2d mass;
  Eigen::Vector2d coriolis;
  Dynamics(false, q1, q2, 0.0, 0.0, &mass, &coriolis);
  return mass;
}

Eigen::Vector2d PantographPlant::CoriolisVector(double q1, double q2, double q1_dot,
                                                double q2_dot) const {
  Eigen::Matrix2d mass;
  Eigen::Vector2d coriolis;
  Dynamics(false, q1, q2, q1_dot, q2_dot, &mass, &coriolis);
  return coriolis;
}

double PantographPlant::Energy(const double* s) const {
  const Eigen::Vector2d q_dot(s[kQ1Dot], s[kQ2Dot]);
  return 0.5 * q_dot.dot(MassMatrix(s[kQ1], s[kQ2]) * q_dot);
}

}  // namespace bps
