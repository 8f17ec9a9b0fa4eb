// The pantograph's dynamics (pantograph_dynamics.h, through the plant of pantograph.h): the
// closed form against the constraint projection, both against the links' own kinetic energy,
// the Euler-Lagrange residuals, energy conservation and power balance under RK4, on the thesis
// rhombus and on a general five-bar.

#include <QTest>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "plants/pantograph/pantograph.h"
#include "pantograph_test_support.h"

namespace bps {
namespace {

using namespace pantograph_test;  // State, P, GeneralParameters, Run, ... (the shared helpers)

// The kinetic energy of the moving links computed from their own positions (FiveBarLinkagePoints
// at q -+ h q_dot, central differences), independently of the reduced mass matrix. h = 1e-6 s:
// velocity errors ~h^2 |q_dot|^3 L ~ 1e-12 m/s from truncation, ~eps L / h ~ 5e-11 m/s from
// rounding, on velocities ~0.3 m/s: a relative error below 1e-9 of T.
double LinkKineticEnergy(const PantographParameters& p, double q1, double q2, double w1,
                         double w2) {
  const FiveBarMassProperties m = p.MassProperties();
  const double h = 1e-6;
  FiveBarPoints plus, minus;
  if (!FiveBarLinkagePoints(p.geometry, q1 + h * w1, q2 + h * w2, &plus) ||
      !FiveBarLinkagePoints(p.geometry, q1 - h * w1, q2 - h * w2, &minus)) {
    return std::nan("");
  }
  auto rate = [h](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return Eigen::Vector2d((a - b) / (2.0 * h));
  };
  // A distal link from elbow e to Q: centre of mass r along it, rotation from its direction.
  auto distal = [&](const Eigen::Vector2d& e_plus, const Eigen::Vector2d& e_minus, double length,
                    double mass, double com, double inertia) {
    const Eigen::Vector2d d_plus = (plus.end_effector - e_plus) / length;
    const Eigen::Vector2d d_minus = (minus.end_effector - e_minus) / length;
    const Eigen::Vector2d d = 0.5 * (d_plus + d_minus), d_dot = rate(d_plus, d_minus);
    const double omega = d.x() * d_dot.y() - d.y() * d_dot.x();
    const Eigen::Vector2d v = rate(e_plus, e_minus) + com * d_dot;
    return 0.5 * mass * v.squaredNorm() + 0.5 * inertia * omega * omega;
  };
  return 0.5 * m.proximal_inertia_left * w1 * w1 + 0.5 * m.proximal_inertia_right * w2 * w2 +
         distal(plus.elbow_left, minus.elbow_left, p.geometry.l3, m.distal_mass_left,
                m.distal_com_left, m.distal_inertia_left) +
         distal(plus.elbow_right, minus.elbow_right, p.geometry.l4, m.distal_mass_right,
                m.distal_com_right, m.distal_inertia_right) +
         0.5 * m.end_effector_mass * rate(plus.end_effector, minus.end_effector).squaredNorm();
}

}  // namespace

class PantographDynamicsTest : public QObject {
  Q_OBJECT

 private slots:
  void closedFormEqualsConstraintProjection();
  void massMatrixIsTheLinksKineticEnergy();
  void eulerLagrangeResidualsVanish();
  void energyConservedWithoutTorqueOrFriction();
  void energyRateIsTorquePowerMinusFriction();
};

void PantographDynamicsTest::closedFormEqualsConstraintProjection() {
  // The plant uses the parallelogram closed form; the general constraint projection must give
  // the same M_a and c, on the thesis rhombus and on a parallelogram with l1 != l2. Both are
  // exact: rounding only, ~100 ulp of |M_a| ~ 1e-2 (relative tolerance 1e-12).
  PantographParameters unequal;
  unequal.geometry.l1 = unequal.geometry.l4 = 0.20;
  unequal.geometry.l2 = unequal.geometry.l3 = 0.25;
  unequal.proximal_mass_right = 0.13;
  unequal.distal_mass_left = 0.08;
  for (const PantographParameters& p : {PantographParameters{}, unequal}) {
    const PantographPlant plant(p);
    QVERIFY(plant.uses_closed_form());
    const FiveBarMassProperties m = p.MassProperties();
    for (const State& s : StatesAboutHome(plant)) {
      const double q1 = s[P::kQ1], q2 = s[P::kQ2], w1 = s[P::kQ1Dot], w2 = s[P::kQ2Dot];
      const Eigen::Matrix2d closed = plant.MassMatrix(q1, q2);
      const Eigen::Matrix2d projected = FiveBarMassMatrixProjected(p.geometry, m, q1, q2);
      QVERIFY2((closed - projected).norm() < 1e-12 * closed.norm(),
               qPrintable(QString::asprintf("%.3g", (closed - projected).norm())));
      const Eigen::Vector2d c_closed = plant.CoriolisVector(q1, q2, w1, w2);
      const Eigen::Vector2d c_projected = FiveBarCoriolisProjected(p.geometry, m, q1, q2, w1, w2);
      QVERIFY2((c_closed - c_projected).norm() < 1e-12 * closed.norm() * (w1 * w1 + w2 * w2),
               qPrintable(QString::asprintf("%.3g", (c_closed - c_projected).norm())));
      QVERIFY(closed.isApprox(closed.transpose()) && closed.determinant() > 0.0);
    }
  }
}

void PantographDynamicsTest::massMatrixIsTheLinksKineticEnergy() {
  // 1/2 q_dot^T M_a q_dot equals the links' kinetic energy summed body by body, for the closed
  // form and for the projection on a general five-bar (tolerance: LinkKineticEnergy).
  for (const PantographParameters& p : {PantographParameters{}, GeneralParameters()}) {
    const PantographPlant plant(p);
    for (const State& s : StatesAboutHome(plant)) {
      const double links = LinkKineticEnergy(p, s[P::kQ1], s[P::kQ2], s[P::kQ1Dot], s[P::kQ2Dot]);
      const double reduced = plant.Energy(s.data());
      QVERIFY2(std::abs(links - reduced) < 1e-8 * reduced,
               qPrintable(QString::asprintf("links %.12g, M_a %.12g", links, reduced)));
    }
  }
}

void PantographDynamicsTest::eulerLagrangeResidualsVanish() {
  // With q_dd = JointAcceleration(tau): d/dt (M_a q_dot) - dT/dq = tau - b q_dot, the
  // derivatives by central differences (h = 1e-6): truncation ~h^2 |M'''| |q_dot|^3 ~ 1e-13,
  // rounding ~eps |M_a| |q_dot|^2 / h ~ 1e-11 N m; tolerance 1e-9 N m against torques ~0.1.
  const double h = 1e-6;
  const Eigen::Vector2d torques[] = {{0.0, 0.0}, {0.1, -0.05}, {-0.2, 0.15}};
  for (const PantographParameters& p : {PantographParameters{}, GeneralParameters()}) {
    const PantographPlant plant(p);
    for (const State& s : StatesAboutHome(plant)) {
      const Eigen::Vector2d q(s[P::kQ1], s[P::kQ2]), w(s[P::kQ1Dot], s[P::kQ2Dot]);
      for (const Eigen::Vector2d& tau : torques) {
        const Eigen::Vector2d q_dd = plant.JointAcceleration(q.x(), q.y(), w.x(), w.y(), tau);
        auto mass = [&](const Eigen::Vector2d& at) { return plant.MassMatrix(at.x(), at.y()); };
        const Eigen::Vector2d momentum_rate =
            (mass(q + h * w) - mass(q - h * w)) / (2.0 * h) * w + mass(q) * q_dd;
        Eigen::Vector2d potential_gradient;  // dT/dq
        for (int i = 0; i < 2; ++i) {
          Eigen::Vector2d dq = Eigen::Vector2d::Zero();
          dq[i] = h;
          potential_gradient[i] = 0.5 * w.dot((mass(q + dq) - mass(q - dq)) / (2.0 * h) * w);
        }
        const Eigen::Vector2d residual =
            momentum_rate - potential_gradient - (tau - p.joint_friction * w);
        QVERIFY2(residual.norm() < 1e-9, qPrintable(QString::asprintf("%.3g", residual.norm())));
      }
    }
  }
}

void PantographDynamicsTest::energyConservedWithoutTorqueOrFriction() {
  // tau = 0, b = 0: the exact flow conserves T, so RK4's energy error is its global error. A
  // bound as for the cart-pole: a local error ~(w dt)^5 / 120 of T per step, w the fastest
  // joint rate, over T_run / dt steps: (w dt)^4 w T_run / 120.
  const struct {
    PantographParameters parameters;
    double w1, w2, seconds, dt;
  } cases[] = {{Free(PantographParameters{}), 1.2, 1.0, 2.0, 0.001},
               {Free(PantographParameters{}), 1.2, 1.0, 2.0, 0.02},
               {Free(PantographParameters{}), 1.2, 1.0, 2.0, 0.01},
               {Free(GeneralParameters()), 0.5, -0.3, 1.0, 0.001},
               {Free(GeneralParameters()), 0.5, -0.3, 1.0, 0.02},
               {Free(GeneralParameters()), 0.5, -0.3, 1.0, 0.01}};
  std::vector<double> drifts;
  for (auto c : cases) {
    c.parameters.dt = c.dt;
    const PantographPlant plant(c.parameters);
    const Eigen::Vector2d home = plant.HomeAngles();
    bool failed = false;
    const int steps = static_cast<int>(std::lround(c.seconds / plant.dt()));
    const std::vector<State> run = Run(
        plant, MakeState(plant, home.x(), home.y(), c.w1, c.w2), steps,
        [](const State&) { return Eigen::Vector2d(0.0, 0.0); }, &failed);
    QVERIFY(!failed);  // stayed clear of the singularities
    const double e0 = plant.Energy(run.front().data());
    double drift = 0.0, fastest = 0.0;
    for (const State& s : run) {
      drift = std::max(drift, std::abs(plant.Energy(s.data()) - e0));
      fastest = std::max({fastest, std::abs(s[P::kQ1Dot]), std::abs(s[P::kQ2Dot])});
    }
    const double bound = std::pow(fastest * plant.dt(), 4) * fastest * c.seconds / 120.0;
    qInfo("closed form %d, dt %g: relative energy drift %.3g, bound %.3g", plant.uses_closed_form(),
          c.dt, drift / e0, bound);
    // The floor 1e-13: at dt = 1e-3 the bound is below rounding, which adds ~1e-16 of T per
    // step over 1000-2000 steps.
    QVERIFY(drift / e0 < std::max(bound, 1e-13));
    drifts.push_back(drift / e0);
  }
  // Convergence at the coarse steps: halving dt divides the drift by at least ~2^3.5 (RK4 is
  // fourth order), so the drift is truncation error; wrong Coriolis terms would leave an
  // energy change that does not shrink with dt.
  QVERIFY2(drifts[1] > 11.0 * drifts[2],
           qPrintable(QString::asprintf("%.3g %.3g", drifts[1], drifts[2])));
  QVERIFY2(drifts[4] > 11.0 * drifts[5],
           qPrintable(QString::asprintf("%.3g %.3g", drifts[4], drifts[5])));
}

void PantographDynamicsTest::energyRateIsTorquePowerMinusFriction() {
  // Instantaneous: dE/dt along (q_dot, q_dd) by central differences of Energy equals
  // tau . q_dot - b |q_dot|^2 (h = 1e-6 s: ~1e-12 W from truncation and rounding on ~0.1 W).
  const double h = 1e-6;
  for (const PantographParameters& p : {PantographParameters{}, GeneralParameters()}) {
    const PantographPlant plant(p);
    for (const State& s : StatesAboutHome(plant)) {
      const double q1 = s[P::kQ1], q2 = s[P::kQ2], w1 = s[P::kQ1Dot], w2 = s[P::kQ2Dot];
      const Eigen::Vector2d tau(0.12 * std::cos(3.0 * q1), -0.07 + 0.1 * std::sin(q2));
      const Eigen::Vector2d q_dd = plant.JointAcceleration(q1, q2, w1, w2, tau);
      const State plus =
          MakeState(plant, q1 + h * w1, q2 + h * w2, w1 + h * q_dd.x(), w2 + h * q_dd.y());
      const State minus =
          MakeState(plant, q1 - h * w1, q2 - h * w2, w1 - h * q_dd.x(), w2 - h * q_dd.y());
      const double rate = (plant.Energy(plus.data()) - plant.Energy(minus.data())) / (2.0 * h);
      const double power =
          tau.dot(Eigen::Vector2d(w1, w2)) - p.joint_friction * (w1 * w1 + w2 * w2);
      QVERIFY2(std::abs(rate - power) < 1e-9,
               qPrintable(QString::asprintf("dE/dt %.12g, power %.12g", rate, power)));
    }
  }
  // Over steps, no friction: the held torque does exactly tau . (q_next - q) of work, so
  // E_next - E = tau . dq to RK4's local error, O(dt^5) per step: computed torque tracking the
  // circle from a 3 mm offset for 2 s, the residuals summed stay below 1e-9 of the summed |dE|.
  {
    PantographParameters p;
    p.joint_friction = 0.0;
    const PantographPlant plant(p);
    double q1 = 0.0, q2 = 0.0;
    QVERIFY(FiveBarInverseKinematics(p.geometry, Eigen::Vector2d(0.003, kL), &q1, &q2));
    const Gains gains{900.0, 900.0, 30.0, 30.0};
    const std::vector<State> run = Run(plant, MakeState(plant, q1, q2, 0.0, 0.0), 2000, gains);
    QCOMPARE(run.size(), std::size_t{2001});
    double residual = 0.0, moved = 0.0;
    for (std::size_t k = 0; k + 1 < run.size(); ++k) {
      const State& s = run[k];
      const State& n = run[k + 1];
      const Eigen::Vector2d tau = plant.JointTorque(s.data(), gains(s).data());
      const double work = tau.x() * (n[P::kQ1] - s[P::kQ1]) + tau.y() * (n[P::kQ2] - s[P::kQ2]);
      const double change = plant.Energy(n.data()) - plant.Energy(s.data());
      residual += std::abs(change - work);
      moved += std::abs(change);
    }
    qInfo("work balance: summed residual %.3g J against summed |dE| %.3g J", residual, moved);
    QVERIFY(residual < 1e-9 * moved);
  }
  // Friction alone (tau = 0, spinning from home): E falls at every step, by b |q_dot|^2 dt
  // (trapezoid rule; its error per step is dt^3 / 12 times b d^2|q_dot|^2/dt^2, which the
  // bound takes from second differences of the run, doubled).
  {
    PantographParameters p;
    p.control_law = PantographControlLaw::kPlainPd;
    p.joint_friction = 0.05;  // 25 x the default, so that friction dominates RK4's error
    const PantographPlant plant(p);
    const double dt = plant.dt(), b = p.joint_friction;
    const Eigen::Vector2d home = plant.HomeAngles();
    const std::vector<State> run = Run(plant, MakeState(plant, home.x(), home.y(), 0.8, 0.6), 1000,
                                       [](const State&) { return Eigen::Vector2d(0.0, 0.0); });
    QCOMPARE(run.size(), std::size_t{1001});
    auto rate_sq = [](const State& s) {
      return s[P::kQ1Dot] * s[P::kQ1Dot] + s[P::kQ2Dot] * s[P::kQ2Dot];
    };
    double residual = 0.0, bound = 0.0;
    for (std::size_t k = 0; k + 1 < run.size(); ++k) {
      const double change = plant.Energy(run[k + 1].data()) - plant.Energy(run[k].data());
      QVERIFY(change < 0.0);
      const double friction = b * 0.5 * dt * (rate_sq(run[k]) + rate_sq(run[k + 1]));
      residual += std::abs(change + friction);
      if (k > 0) {
        const double curvature =
            (rate_sq(run[k + 1]) - 2.0 * rate_sq(run[k]) + rate_sq(run[k - 1])) / (dt * dt);
        bound += 2.0 * b * dt * dt * dt / 12.0 * std::abs(curvature);
      }
    }
    qInfo("friction: summed residual %.3g J, trapezoid bound %.3g J", residual, bound);
    QVERIFY(residual < bound + 1e-15);
  }
}

}  // namespace bps

QTEST_GUILESS_MAIN(bps::PantographDynamicsTest)
#include "pantograph_dynamics_test.moc"
