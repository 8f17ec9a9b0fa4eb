// The pantograph plant (pantograph.h): parameters, its start and reference, computed torque
// making the error exactly second order (and a model error breaking it), plain PD tracking,
// saturation, failures (box, singularity, NaN) and StepBatch, on the default and on a general
// five-bar.

#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "plants/pantograph/pantograph.h"
#include "pantograph_test_support.h"

namespace bps {
namespace {

using namespace pantograph_test;  // State, P, GeneralParameters, Run, ... (the shared helpers)

// The solution of e_dd + kd e_dot + kp e = 0 from (e0, v0) at time t, underdamped kd^2 < 4 kp.
double SecondOrder(double kp, double kd, double e0, double v0, double t) {
  const double sigma = 0.5 * kd, omega = std::sqrt(kp - sigma * sigma);
  return std::exp(-sigma * t) *
         (e0 * std::cos(omega * t) + (v0 + sigma * e0) / omega * std::sin(omega * t));
}

// The gains of the linearisation tests: omega 30 and 20 rad/s, zeta 0.5 and 0.4.
const Gains kLinearisationGains{900.0, 400.0, 30.0, 16.0};

struct ErrorDynamics {
  bool completed = false;         // 1 s without a failure
  double worst_sampled = 0.0;     // max |e - e_sampled_data_model| (m)
  double worst_continuous = 0.0;  // max |e - e_second_order| (m)
  double fastest = 0.0;           // max |e_dot| (m/s)
  double largest_torque = 0.0;    // max |tau_i| (N m)
  double final_error = 0.0;       // |e(1 s)| (m)
};

// Computed torque with kLinearisationGains for 1 s from a (3, -2) mm offset at rest, compared
// with (1) the sampled-data model: over a step the commanded task acceleration is held, so
// e_dd = -a_k plus the reference's own change, which this recursion integrates exactly; and
// (2) the continuous solution of e_dd + Kd e_dot + Kp e = 0.
ErrorDynamics MeasureErrorDynamics(const PantographParameters& p) {
  const PantographPlant plant(p);
  const Gains& gains = kLinearisationGains;
  const Eigen::Vector2d centre(p.reference_center_x, p.reference_center_y);
  ErrorDynamics out;
  double q1 = 0.0, q2 = 0.0;
  if (!FiveBarInverseKinematics(p.geometry, centre + Eigen::Vector2d(-0.003, 0.002), &q1, &q2)) {
    return out;
  }
  const State start = MakeState(plant, q1, q2, 0.0, 0.0);
  const double h = plant.dt();
  const int steps = static_cast<int>(std::lround(1.0 / h));
  const std::vector<State> run = Run(plant, start, steps, gains);
  out.completed = static_cast<int>(run.size()) == steps + 1;
  Eigen::Vector2d e(start[P::kEx], start[P::kEy]), v(start[P::kExDot], start[P::kEyDot]);
  for (std::size_t k = 0; k + 1 < run.size(); ++k) {
    const double t = k * h;
    const auto r0 = plant.Reference(t), r1 = plant.Reference(t + h);
    const Eigen::Vector2d a(gains.kp_x * e.x() + gains.kd_x * v.x(),
                            gains.kp_y * e.y() + gains.kd_y * v.y());
    e += h * v - 0.5 * h * h * a +
         (r1.position - r0.position - h * r0.velocity - 0.5 * h * h * r0.acceleration);
    v += -h * a + (r1.velocity - r0.velocity - h * r0.acceleration);
    const State& s = run[k + 1];
    const Eigen::Vector2d actual(s[P::kEx], s[P::kEy]);
    out.worst_sampled = std::max(out.worst_sampled, (e - actual).norm());
    const Eigen::Vector2d ideal(SecondOrder(gains.kp_x, gains.kd_x, start[P::kEx], 0.0, t + h),
                                SecondOrder(gains.kp_y, gains.kd_y, start[P::kEy], 0.0, t + h));
    out.worst_continuous = std::max(out.worst_continuous, (ideal - actual).norm());
    out.fastest = std::max(out.fastest, std::hypot(s[P::kExDot], s[P::kEyDot]));
    out.largest_torque =
        std::max(out.largest_torque,
                 plant.JointTorque(run[k].data(), gains(run[k]).data()).cwiseAbs().maxCoeff());
  }
  out.final_error = std::hypot(run.back()[P::kEx], run.back()[P::kEy]);
  return out;
}

}  // namespace

class PantographTest : public QObject {
  Q_OBJECT

 private slots:
  void namesAndDimensions();
  void parametersAreValidAndChecked();
  void startsAtHomeAtRest();
  void referenceMatchesItsDerivatives();
  void computedTorqueMakesTheErrorSecondOrder();
  void modelMismatchBreaksTheLinearisation();
  void plainPdTracksWithBoundedError();
  void torqueIsSaturated();
  void leavingTheBoxFails();
  void approachingASingularityFails();
  void nanActionFails();
  void stepBatchEqualsStep();
};

void PantographTest::namesAndDimensions() {
  const PantographPlant plant;
  QCOMPARE(plant.state_dim(), 9);
  QCOMPARE(plant.action_dim(), 2);
  QCOMPARE(plant.dt(), 0.001);
  const std::vector<std::string> names = {"e_x", "e_y",    "e_x_dot", "e_y_dot", "q1",
                                          "q2",  "q1_dot", "q2_dot",  "t"};
  QVERIFY(plant.state_names() == names);
  QVERIFY(plant.action_names() == std::vector<std::string>({"a_x", "a_y"}));
  QVERIFY(plant.uses_closed_form());
  QVERIFY(!PantographPlant(GeneralParameters()).uses_closed_form());
}

void PantographTest::parametersAreValidAndChecked() {
  std::string error;
  QVERIFY2(PantographParameters{}.IsValid(&error), error.c_str());
  QVERIFY2(GeneralParameters().IsValid(&error), error.c_str());
  // Each bad value is reported by its field's name.
  const struct {
    std::function<void(PantographParameters&)> spoil;
    const char* field;
  } cases[] = {
      {[](PantographParameters& p) { p.geometry.l3 = 0.0; }, "geometry.l3"},
      {[](PantographParameters& p) { p.distal_mass_left = -0.1; }, "distal_mass_left"},
      {[](PantographParameters& p) { p.dt = std::nan(""); }, "dt"},
      {[](PantographParameters& p) { p.torque_limit = 0.0; }, "torque_limit"},
      {[](PantographParameters& p) { p.workspace_y_max = p.workspace_y_min; }, "workspace_y_max"},
      {[](PantographParameters& p) { p.reference_radius = 0.03; }, "reference_radius"},
      {[](PantographParameters& p) {
         p.proximal_mass_left = 0.0;
         p.motor_inertia = 0.0;
       },
       "motor_inertia"},
      {[](PantographParameters& p) {
         p.reference_center_y = 0.6;  // out of reach (2L = 0.45 m), box moved with it
         p.workspace_y_min = 0.5;
         p.workspace_y_max = 0.7;
       },
       "reference_center_x"},
  };
  for (const auto& c : cases) {
    PantographParameters p;
    c.spoil(p);
    error.clear();
    QVERIFY2(!p.IsValid(&error), c.field);
    QVERIFY2(error.rfind(c.field, 0) == 0, error.c_str());
  }
  // An invalid plant is still safe to use: an unreachable start gives a failed state.
  PantographParameters unreachable;
  unreachable.reference_center_y = 0.6;
  const PantographPlant plant(unreachable);
  Rng rng(0);
  State s;
  plant.SampleInitialState(s.data(), rng);
  QVERIFY(plant.IsFailure(s.data()));
}

void PantographTest::startsAtHomeAtRest() {
  // Thesis 6.3: every run starts at cw = (0, 225.14 mm), q1 = 5 pi/6, q2 = pi/6, at rest;
  // the radius ramp starts the reference there too, so the error starts at zero (rounding of
  // the IK: 1e-14 rad, 1e-15 m).
  const PantographPlant plant;
  Rng rng(0);
  State s;
  plant.SampleInitialState(s.data(), rng);
  QVERIFY(std::abs(s[P::kQ1] - 5.0 * kPi / 6.0) < 1e-14);
  QVERIFY(std::abs(s[P::kQ2] - kPi / 6.0) < 1e-14);
  QCOMPARE(s[P::kQ1Dot], 0.0);
  QCOMPARE(s[P::kQ2Dot], 0.0);
  QCOMPARE(s[P::kTime], 0.0);
  for (int k : {P::kEx, P::kEy, P::kExDot, P::kEyDot}) QVERIFY(std::abs(s[k]) < 1e-15);
  QVERIFY((plant.EndEffector(s.data()) - Eigen::Vector2d(0.0, kL)).norm() < 1e-15);
  QVERIFY(!plant.IsFailure(s.data()));
  const PantographPlant::ReferencePoint start = plant.Reference(0.0);
  QCOMPARE(start.velocity, Eigen::Vector2d(0.0, 0.0));
  QCOMPARE(start.acceleration, Eigen::Vector2d(0.0, 0.0));
  // Without the ramp the run starts on the circle, at rest, at the reference's t = 0 point.
  PantographParameters no_ramp;
  no_ramp.reference_ramp_time = 0.0;
  const PantographPlant on_circle(no_ramp);
  on_circle.SampleInitialState(s.data(), rng);
  QVERIFY((on_circle.EndEffector(s.data()) - Eigen::Vector2d(0.02, kL)).norm() < 1e-15);
  QVERIFY(std::abs(s[P::kEx]) < 1e-15 && std::abs(s[P::kEy]) < 1e-15);
}

void PantographTest::referenceMatchesItsDerivatives() {
  const PantographPlant plant;
  const double period = 2.5, radius = 0.02;
  // Central differences with h = 1e-5 s: truncation h^2 / 6 times the next derivative (jerk
  // <= 10 m/s^3, snap <= 300 m/s^4 in the ramp) ~ 5e-9, rounding eps * 0.25 / h ~ 6e-12.
  const double h = 1e-5;
  for (double t : {0.05, 0.2, 0.31, 0.499, 0.7, 1.9, 3.3, 4.99}) {
    const auto minus = plant.Reference(t - h), plus = plant.Reference(t + h);
    const auto at = plant.Reference(t);
    QVERIFY((at.velocity - (plus.position - minus.position) / (2.0 * h)).norm() < 1e-8);
    QVERIFY((at.acceleration - (plus.velocity - minus.velocity) / (2.0 * h)).norm() < 1e-8);
  }
  // After the ramp: on the circle, at the speed of one turn per 2.5 s, periodic (rounding).
  for (double t : {0.5, 1.0, 2.2}) {
    const auto at = plant.Reference(t);
    QVERIFY(std::abs((at.position - Eigen::Vector2d(0.0, kL)).norm() - radius) < 1e-15);
    QVERIFY(std::abs(at.velocity.norm() - 2.0 * kPi * radius / period) < 1e-15);
    QVERIFY((plant.Reference(t + period).position - at.position).norm() < 1e-15);
  }
  // The ramp joins the circle without a jump: value, rate and acceleration continuous at
  // t = ramp_time: across 2e-9 s each changes by at most 2e-9 times the next derivative's
  // bound (speed <= 0.08 m/s, acceleration <= 0.5 m/s^2, jerk <= 10 m/s^3), so a jump of
  // even 1e-6 would show.
  const auto before = plant.Reference(0.5 - 1e-9), after = plant.Reference(0.5 + 1e-9);
  QVERIFY((before.position - after.position).norm() < 2e-10);
  QVERIFY((before.velocity - after.velocity).norm() < 1e-9);
  QVERIFY((before.acceleration - after.acceleration).norm() < 2e-8);
}

void PantographTest::computedTorqueMakesTheErrorSecondOrder() {
  // With the exact model, tau = M_a J^-1 (x_ref_dd + a - J_dot q_dot) + c + b q_dot makes
  // e_dd = -a at every sampling instant; a = Kp e + Kd e_dot then gives e_dd + Kd e_dot + Kp e
  // = 0 per axis, decoupled, from a (3, -2) mm offset at rest, on both geometries.
  for (const PantographParameters& p : {PantographParameters{}, GeneralParameters()}) {
    const ErrorDynamics at_dt = MeasureErrorDynamics(p);
    PantographParameters fine = p;
    fine.dt = 0.5 * p.dt;
    const ErrorDynamics at_half_dt = MeasureErrorDynamics(fine);
    const double h = p.dt, offset = std::hypot(0.003, 0.002);
    qInfo(
        "geometry base %.2f: sampled-data deviation %.3g m (dt/2: %.3g), continuous %.3g m "
        "(bound %.3g), peak torque %.3g N m",
        p.geometry.base, at_dt.worst_sampled, at_half_dt.worst_sampled, at_dt.worst_continuous,
        h * at_dt.fastest, at_dt.largest_torque);
    QVERIFY(at_dt.completed && at_half_dt.completed);
    QVERIFY(at_dt.largest_torque < p.torque_limit);  // no saturation: the linear theory applies
    // (1) Against the sampled-data model (MeasureErrorDynamics): what is left is the drift of
    // the task acceleration within a step under the held torque, a first-order effect of the
    // hold. It is small (below 2e-4 of the offset) and halves with dt (observed ratio >= 1.7
    // of the exact 2), so in the limit the computed torque is exact.
    QVERIFY(at_dt.worst_sampled < 2e-4 * offset);
    QVERIFY(at_dt.worst_sampled > 1.7 * at_half_dt.worst_sampled);
    // (2) Against the continuous solution the zero-order hold acts as a delay of about h / 2
    // on the feedback: a deviation below h |e_dot|max (twice h / 2, for the loop's resonance
    // gain ~1.2) is the sample-and-hold's, not the plant's; it too halves with dt.
    QVERIFY(at_dt.worst_continuous < h * at_dt.fastest);
    QVERIFY(at_dt.worst_continuous > 1.7 * at_half_dt.worst_continuous);
    // And the transient is over after 1 s: the envelopes exp(-sigma t), sigma = 15 and 8 1/s,
    // are down to 3e-7 and 3.4e-4 (times the sine's amplitude factor ~1.1) of the offset;
    // allow 4e-4 of it plus the hold's share.
    QVERIFY(at_dt.final_error < 4e-4 * offset + h * at_dt.fastest);
  }
}

void PantographTest::modelMismatchBreaksTheLinearisation() {
  // A computed torque with masses 30% low no longer cancels the dynamics: the error leaves the
  // second-order solution by far more than the sample-and-hold (>10 x) yet still decays.
  PantographParameters p;
  p.model_mass_scale = 0.7;
  const PantographPlant plant(p);
  double q1 = 0.0, q2 = 0.0;
  QVERIFY(FiveBarInverseKinematics(p.geometry, Eigen::Vector2d(-0.003, kL + 0.002), &q1, &q2));
  const Gains gains{900.0, 400.0, 30.0, 16.0};
  const State start = MakeState(plant, q1, q2, 0.0, 0.0);
  const std::vector<State> run = Run(plant, start, 1000, gains);
  double worst = 0.0, fastest = 0.0;
  for (std::size_t k = 1; k < run.size(); ++k) {
    const double t = k * plant.dt();
    const Eigen::Vector2d ideal(SecondOrder(900.0, 30.0, start[P::kEx], 0.0, t),
                                SecondOrder(400.0, 16.0, start[P::kEy], 0.0, t));
    worst = std::max(worst, (ideal - Eigen::Vector2d(run[k][P::kEx], run[k][P::kEy])).norm());
    fastest = std::max(fastest, std::hypot(run[k][P::kExDot], run[k][P::kEyDot]));
  }
  qInfo("mass model x0.7: deviation %.3g m against a hold share %.3g m", worst,
        plant.dt() * fastest);
  QVERIFY(worst > 10.0 * plant.dt() * fastest);
  QVERIFY(std::hypot(run.back()[P::kEx], run.back()[P::kEy]) < 1e-4);
}

void PantographTest::plainPdTracksWithBoundedError() {
  // tau = J^T (Kp e + Kd e_dot): the error is that of a mass-spring-damper driven by the
  // inertial force of the reference, |e| ~ |M_x x_ref_dd| / Kp, M_x = J^-T M_a J^-1 the task
  // inertia, plus the friction's share |J^-T b q_dot| / Kp. Bound: 3 times that estimate with
  // the largest reference acceleration, over the whole 5 s run (two turns), no failure.
  PantographParameters p;
  p.control_law = PantographControlLaw::kPlainPd;
  const PantographPlant plant(p);
  Rng rng(0);
  State start;
  plant.SampleInitialState(start.data(), rng);
  const double kp = 1000.0, kd = 20.0;  // N/m, N s/m
  bool failed = true;
  const std::vector<State> run = Run(plant, start, 5000, Gains{kp, kp, kd, kd}, &failed);
  QVERIFY(!failed);
  QCOMPARE(run.size(), std::size_t{5001});
  double largest_error = 0.0, largest_force = 0.0;
  for (const State& s : run) {
    largest_error = std::max(largest_error, std::hypot(s[P::kEx], s[P::kEy]));
    const Eigen::Matrix2d j = FiveBarJacobian(p.geometry, s[P::kQ1], s[P::kQ2]);
    const Eigen::Matrix2d j_inverse = j.inverse();
    const Eigen::Matrix2d task_inertia =
        j_inverse.transpose() * plant.MassMatrix(s[P::kQ1], s[P::kQ2]) * j_inverse;
    const Eigen::Vector2d inertial = task_inertia * plant.Reference(s[P::kTime]).acceleration;
    const Eigen::Vector2d friction =
        j_inverse.transpose() * (p.joint_friction * Eigen::Vector2d(s[P::kQ1Dot], s[P::kQ2Dot]));
    largest_force = std::max(largest_force, inertial.norm() + friction.norm());
  }
  qInfo("plain PD: largest error %.3g mm, estimate %.3g mm", 1e3 * largest_error,
        1e3 * largest_force / kp);
  QVERIFY(largest_error < 3.0 * largest_force / kp);
  // Not vacuous: the error is not zero either (plain PD lags without a model).
  QVERIFY(largest_error > 0.1 * largest_force / kp);
}

void PantographTest::torqueIsSaturated() {
  const PantographPlant plant;
  Rng rng(0);
  State s;
  plant.SampleInitialState(s.data(), rng);
  const double limit = plant.parameters().torque_limit;
  // A command far beyond the motors: each torque clipped to +-limit, with its sign.
  const Eigen::Vector2d huge(1e4, -3e4);
  const Eigen::Vector2d tau = plant.JointTorque(s.data(), huge.data());
  QCOMPARE(tau.cwiseAbs(), Eigen::Vector2d(limit, limit));
  // Plain PD: tau = J^T a below the limit (J(home) times a 2 N force: ~0.4 N m).
  PantographParameters pd;
  pd.control_law = PantographControlLaw::kPlainPd;
  const PantographPlant pd_plant(pd);
  const Eigen::Vector2d force(1.5, -2.0);
  const Eigen::Vector2d expected =
      FiveBarJacobian(pd.geometry, s[P::kQ1], s[P::kQ2]).transpose() * force;
  QVERIFY((pd_plant.JointTorque(s.data(), force.data()) - expected).norm() < 1e-15);
  // The saturated step is the step with tau = +-limit held: the first RK4 stage's
  // acceleration shows in q_dot after one step (to O(dt^2) of the change in acceleration).
  State next;
  plant.Step(s.data(), huge.data(), next.data(), rng);
  const Eigen::Vector2d q_dd = plant.JointAcceleration(s[P::kQ1], s[P::kQ2], 0.0, 0.0, tau);
  const Eigen::Vector2d dw(next[P::kQ1Dot] / plant.dt(), next[P::kQ2Dot] / plant.dt());
  QVERIFY2(
      (dw - q_dd).norm() < 1e-2 * q_dd.norm(),
      qPrintable(QString::asprintf("%.6g %.6g vs %.6g %.6g", dw.x(), dw.y(), q_dd.x(), q_dd.y())));
}

void PantographTest::leavingTheBoxFails() {
  // A constant push to +x (plain PD: a task force; computed torque: an acceleration) drives Q
  // out of the box (x <= 150 mm): Step() turns false on the first state outside, within one
  // step's travel of the wall, and every state before it is a success.
  for (const auto law : {PantographControlLaw::kPlainPd, PantographControlLaw::kComputedTorque}) {
    PantographParameters p;
    p.control_law = law;
    const PantographPlant plant(p);
    Rng rng(0);
    State start;
    plant.SampleInitialState(start.data(), rng);
    const Eigen::Vector2d push = law == PantographControlLaw::kPlainPd ? Eigen::Vector2d(2.0, 0.0)
                                                                       : Eigen::Vector2d(3.0, 0.0);
    bool failed = false;
    const std::vector<State> run = Run(
        plant, start, 5000, [&](const State&) { return push; }, &failed);
    QVERIFY(failed);
    const State& last = run.back();
    const State& before = run[run.size() - 2];
    QVERIFY(plant.IsFailure(last.data()));
    QVERIFY(!plant.IsFailure(before.data()));
    const double x = plant.EndEffector(last.data()).x();
    const double step_travel = plant.EndEffectorVelocity(last.data()).norm() * plant.dt();
    QVERIFY(x > p.workspace_x_max && x < p.workspace_x_max + 2.0 * step_travel);
  }
}

void PantographTest::approachingASingularityFails() {
  // With the box out of the way, pushing Q outwards stretches the arms (|Q| -> 2L, q1 - q2 ->
  // 0) and pushing it inwards folds them (|Q| -> 0, q1 - q2 -> pi). Either way the plant fails
  // when sin(q1 - q2) drops below the margin, before the singularity itself: all states finite
  // and the failed one still at a positive sine, within one step of the margin.
  for (const auto law : {PantographControlLaw::kPlainPd, PantographControlLaw::kComputedTorque}) {
    for (const double direction : {+1.0, -1.0}) {
      PantographParameters p;
      p.control_law = law;
      p.workspace_x_min = p.workspace_y_min = -1.0;
      p.workspace_x_max = p.workspace_y_max = 1.0;
      const PantographPlant plant(p);
      Rng rng(0);
      State start;
      plant.SampleInitialState(start.data(), rng);
      const Eigen::Vector2d push(0.0,
                                 direction * (law == PantographControlLaw::kPlainPd ? 1.0 : 5.0));
      bool failed = false;
      const std::vector<State> run = Run(
          plant, start, 5000, [&](const State&) { return push; }, &failed);
      QVERIFY(failed);
      for (const State& s : run) {
        for (double x : s) QVERIFY(std::isfinite(x));
      }
      const State& last = run.back();
      const double sine = std::sin(last[P::kQ1] - last[P::kQ2]);
      const double sine_rate =
          std::abs(std::cos(last[P::kQ1] - last[P::kQ2]) * (last[P::kQ1Dot] - last[P::kQ2Dot]));
      QVERIFY2(sine <= p.singularity_margin &&
                   sine > p.singularity_margin - 2.0 * sine_rate * plant.dt(),
               qPrintable(QString::asprintf("sine %.4g, rate %.3g", sine, sine_rate)));
      QVERIFY(plant.IsFailure(last.data()));
      // Outward the end effector is near full stretch, inward near the motors.
      const double reach = plant.EndEffector(last.data()).norm();
      QVERIFY(direction > 0 ? reach > 2.0 * kL * 0.99 : reach < 2.0 * kL * 0.06);
    }
  }
}

void PantographTest::nanActionFails() {
  for (const auto law : {PantographControlLaw::kPlainPd, PantographControlLaw::kComputedTorque}) {
    PantographParameters p;
    p.control_law = law;
    const PantographPlant plant(p);
    Rng rng(0);
    State s, next;
    plant.SampleInitialState(s.data(), rng);
    const double nan_action[2] = {std::nan(""), 0.0};
    QVERIFY(!plant.Step(s.data(), nan_action, next.data(), rng));
    QVERIFY(plant.IsFailure(next.data()));
    // A non-finite state is a failure too, and stepping it again stays one.
    State again;
    const double zero[2] = {0.0, 0.0};
    QVERIFY(!plant.Step(next.data(), zero, again.data(), rng));
  }
  const PantographPlant plant;
  State s;
  Rng rng(0);
  plant.SampleInitialState(s.data(), rng);
  s[P::kTime] = std::nan("");
  QVERIFY(plant.IsFailure(s.data()));
}

void PantographTest::stepBatchEqualsStep() {
  // StepBatch (structure-of-arrays) and IsFailureBatch give Step's and IsFailure's results bit
  // for bit, a NaN particle affecting only itself.
  const PantographPlant plant;
  const int count = 5;
  std::vector<State> states;
  for (int i = 0; i < count; ++i) {
    double q1 = 0.0, q2 = 0.0;
    FiveBarInverseKinematics(plant.parameters().geometry,
                             Eigen::Vector2d(0.01 * i - 0.02, kL + 0.004 * i), &q1, &q2);
    states.push_back(MakeState(plant, q1, q2, 0.1 * i, -0.2, 0.3));
  }
  std::vector<double> s(9 * count), a(2 * count), next(9 * count);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < 9; ++k) s[k * count + i] = states[i][k];
    a[i] = 2.0 * i - 3.0;
    a[count + i] = 1.0 - i;
  }
  a[2] = std::nan("");
  Rng rng(0);
  plant.StepBatch(s.data(), a.data(), count, next.data(), rng);
  std::vector<char> failed(count);
  plant.IsFailureBatch(next.data(), count, failed.data());
  for (int i = 0; i < count; ++i) {
    const double one_a[2] = {a[i], a[count + i]};
    State one_next;
    const bool ok = plant.Step(states[i].data(), one_a, one_next.data(), rng);
    for (int k = 0; k < 9; ++k) {
      QVERIFY(next[k * count + i] == one_next[k] ||
              (std::isnan(next[k * count + i]) && std::isnan(one_next[k])));
    }
    QCOMPARE(failed[i] != 0, !ok);
    QCOMPARE(ok, i != 2);
  }
}

}  // namespace bps

QTEST_GUILESS_MAIN(bps::PantographTest)
#include "pantograph_test.moc"
