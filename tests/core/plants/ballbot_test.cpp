// The 3D ballbot of SPEC.md 3.3 proven by physics: the power balance dE/dt = tau . psi_dot at
// random states (so energy is conserved without torque), energy over a free motion, the power
// test of the torque map, the linearisation at upright against SPEC's reference, an LQR gain of
// that linearisation balancing the nonlinear model from 5 deg, StepBatch against Step, and the
// failure test.

#include <QTest>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "control/lqr.h"
#include "plants/ballbot/ballbot.h"

namespace bps {
namespace {

using State = Ballbot::State;
using Torques = Ballbot::Torques;
constexpr double kDegree = std::numbers::pi / 180.0;

// A state well inside the working range: tilts up to 15 deg, any yaw, rates of a few rad/s.
State RandomState(Rng& rng) {
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); };
  State s;
  s[Ballbot::kPhiX] = uniform(-15.0, 15.0) * kDegree;
  s[Ballbot::kPhiY] = uniform(-15.0, 15.0) * kDegree;
  s[Ballbot::kPhiZ] = uniform(-std::numbers::pi, std::numbers::pi);
  s[Ballbot::kThetaX] = uniform(-3.0, 3.0);
  s[Ballbot::kThetaY] = uniform(-3.0, 3.0);
  for (int k : {Ballbot::kPhiXDot, Ballbot::kPhiYDot, Ballbot::kPhiZDot, Ballbot::kThetaXDot,
                Ballbot::kThetaYDot}) {
    s[k] = uniform(-3.0, 3.0);
  }
  return s;
}

// d/dh E(s + h f) at h = 0: central differences with one Richardson step, error O(h^4) plus
// ~eps |E| / h from rounding, below 1e-9 |f| for h = 1e-3 and |E| of tens of joules.
double DirectionalDerivative(const Ballbot& plant, const State& s, const State& f) {
  auto energy_at = [&](double h) {
    State moved;
    for (int k = 0; k < Ballbot::kStateDim; ++k) moved[k] = s[k] + h * f[k];
    return plant.Energy(moved);
  };
  auto central = [&](double h) { return (energy_at(h) - energy_at(-h)) / (2.0 * h); };
  const double h = 1e-3;
  return (4.0 * central(h / 2.0) - central(h)) / 3.0;
}

// The Jacobian of ds/dt at upright, at rest, no torque, by central differences (step 1e-6: the
// equations are smooth, so truncation ~1e-12 and rounding ~1e-10 per entry).
Eigen::MatrixXd ContinuousJacobianAtUpright(const Ballbot& plant) {
  Eigen::MatrixXd A(Ballbot::kStateDim, Ballbot::kStateDim);
  const Torques no_torque = {0.0, 0.0, 0.0};
  constexpr double h = 1e-6;
  for (int k = 0; k < Ballbot::kStateDim; ++k) {
    State plus{}, minus{};
    plus[k] = h;
    minus[k] = -h;
    const State dp = plant.Derivative(plus, no_torque);
    const State dm = plant.Derivative(minus, no_torque);
    for (int i = 0; i < Ballbot::kStateDim; ++i) A(i, k) = (dp[i] - dm[i]) / (2.0 * h);
  }
  return A;
}

BallbotParameters ThesisParameters() { return BallbotParameters{}; }

}  // namespace

class BallbotTest : public QObject {
  Q_OBJECT
 private slots:
  void powerBalanceHoldsAtRandomStates();
  void energyIsConservedWithoutTorque();
  void rigidCoRotationNeedsNoMotorPower();
  void linearisationMatchesTheReference();
  void lqrOfTheLinearisationBalancesFromFiveDegrees();
  void stepBatchMatchesStep();
  void failsBeyondTwentyDegreesAndOnNonFiniteStates();
  void namesUnitsAndTask();
};

void BallbotTest::powerBalanceHoldsAtRandomStates() {
  // Along the flow, dE/dt = dE/ds . f(s, tau) must equal the motors' power tau . psi_dot (the
  // generalised force J_psi^T tau does work J_psi^T tau . q_dot). This checks M, h and J_psi
  // against each other at once: an error in any term of h breaks it.
  const Ballbot plant(ThesisParameters());
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const State s = RandomState(rng);
    const Torques tau = {4.0 * Uniform01(rng) - 2.0, 4.0 * Uniform01(rng) - 2.0,
                         4.0 * Uniform01(rng) - 2.0};
    const State f = plant.Derivative(s, tau);
    const Torques psi_dot = plant.WheelRates(s);
    const double power = tau[0] * psi_dot[0] + tau[1] * psi_dot[1] + tau[2] * psi_dot[2];
    const double rate = DirectionalDerivative(plant, s, f);
    // The rate sums terms of up to ~1e3 W (accelerations of ~100 rad/s^2 against momenta of a
    // few kg m^2/s); 1e-6 of that is far above the difference error (~1e-9) and far below any
    // missing Coriolis or gravity term (which would show at order 1-100 W).
    QVERIFY2(std::abs(rate - power) <= 1e-3,
             qPrintable(QString::asprintf("trial %d: dE/dt %.9g vs power %.9g", trial, rate,
                                          power)));
  }
}

void BallbotTest::energyIsConservedWithoutTorque() {
  // A free motion (no torque, no friction) from a tilted, spinning state: with gravity the body
  // falls, so integrate only while it stays within 20 deg, at dt = 1e-3; RK4's local error
  // ~dt^5 |E^(5)| keeps the drift below 1e-7 of the energy's range over 0.3 s.
  BallbotParameters parameters = ThesisParameters();
  parameters.dt = 1e-3;
  const Ballbot plant(parameters);
  State s{};
  s[Ballbot::kPhiX] = 2.0 * kDegree;
  s[Ballbot::kPhiY] = -1.0 * kDegree;
  s[Ballbot::kPhiZDot] = 1.5;
  s[Ballbot::kPhiXDot] = -0.3;
  s[Ballbot::kThetaXDot] = 0.8;
  s[Ballbot::kThetaYDot] = -0.5;
  const double start = plant.Energy(s);
  const double a[3] = {0.0, 0.0, 0.0};
  Rng rng(0);
  double largest_drift = 0.0;
  for (int step = 0; step < 300; ++step) {
    State next;
    QVERIFY(plant.Step(s.data(), a, next.data(), rng));
    s = next;
    largest_drift = std::max(largest_drift, std::abs(plant.Energy(s) - start));
  }
  qInfo("energy %.9f J, largest drift %.3g J over 0.3 s", start, largest_drift);
  QVERIFY(largest_drift < 1e-7 * std::abs(start));
  // And the motion was not trivial: the tilt moved.
  QVERIFY(std::abs(s[Ballbot::kPhiX] - 2.0 * kDegree) > 1e-3);
}

void BallbotTest::rigidCoRotationNeedsNoMotorPower() {
  // Ball and body turning together as one rigid body (the ball's world angular velocity equals
  // the body's, whose vertical component must then be 0 as the ball does not spin about the
  // vertical) leave every wheel at rest relative to the body: no torque can do work then. A
  // derivation with a wrong torque map (SPEC.md 3.3's suspect reference) fails this.
  const Ballbot plant(ThesisParameters());
  Rng rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    State s = RandomState(rng);
    const double y = s[Ballbot::kPhiY], z = s[Ballbot::kPhiZ];
    // World angular velocity of R = Rz Ry Rx: w = e_z z_dot + Rz e_y y_dot + Rz Ry e_x x_dot.
    // Choose x_dot and y_dot freely and z_dot so that w_z = -sin(y) x_dot + z_dot = 0.
    const double x_dot = s[Ballbot::kPhiXDot], y_dot = s[Ballbot::kPhiYDot];
    const double z_dot = std::sin(y) * x_dot;
    const double wx = -std::sin(z) * y_dot + std::cos(z) * std::cos(y) * x_dot;
    const double wy = std::cos(z) * y_dot + std::sin(z) * std::cos(y) * x_dot;
    s[Ballbot::kPhiZDot] = z_dot;
    s[Ballbot::kThetaXDot] = wx;
    s[Ballbot::kThetaYDot] = wy;
    const Torques psi_dot = plant.WheelRates(s);
    for (double rate : psi_dot) QVERIFY2(std::abs(rate) < 1e-12, qPrintable(QString::number(rate)));
  }
  // And the map is not trivially zero: the ball turning alone turns the wheels.
  State ball_only{};
  ball_only[Ballbot::kThetaXDot] = 1.0;
  const Torques psi_dot = plant.WheelRates(ball_only);
  QVERIFY(std::abs(psi_dot[0]) + std::abs(psi_dot[1]) + std::abs(psi_dot[2]) > 1.0);
}

void BallbotTest::linearisationMatchesTheReference() {
  // SPEC.md 3.3: A(phidot_x, phi_x) = 37.49, A(thetadot_x, phi_x) = -72.21, eigenvalues about
  // +-6.12 and six zeros, within 1% (the tolerance; the reference prints 4 digits).
  const Ballbot plant(ThesisParameters());
  const Eigen::MatrixXd A = ContinuousJacobianAtUpright(plant);
  const double phi_dd = A(Ballbot::kPhiXDot, Ballbot::kPhiX);
  const double theta_dd = A(Ballbot::kThetaXDot, Ballbot::kPhiX);
  qInfo("A(phidot_x, phi_x) = %.4f (37.49), A(thetadot_x, phi_x) = %.4f (-72.21)", phi_dd,
        theta_dd);
  QVERIFY(std::abs(phi_dd / 37.49 - 1.0) < 0.01);
  QVERIFY(std::abs(theta_dd / -72.21 - 1.0) < 0.01);
  // The y plane mirrors it (Theta_y = 2.025 against Theta_x = 2.026): same magnitudes, and the
  // ball rolls the same way as the body leans (the signs of the y convention are the x ones').
  QVERIFY(std::abs(A(Ballbot::kPhiYDot, Ballbot::kPhiY) / 37.49 - 1.0) < 0.01);
  QVERIFY(std::abs(A(Ballbot::kThetaYDot, Ballbot::kPhiY) / -72.21 - 1.0) < 0.01);
  const Eigen::VectorXcd eigenvalues = A.eigenvalues();
  std::vector<double> magnitudes;
  int zeros = 0, unstable = 0, stable = 0;
  for (const std::complex<double>& lambda : eigenvalues) {
    if (std::abs(lambda) < 1e-6) {
      ++zeros;
    } else {
      QVERIFY(std::abs(lambda.imag()) < 1e-9);
      QVERIFY2(std::abs(std::abs(lambda.real()) / 6.12 - 1.0) < 0.01,
               qPrintable(QString::number(lambda.real())));
      (lambda.real() > 0 ? unstable : stable)++;
    }
  }
  QCOMPARE(zeros, 6);
  QCOMPARE(unstable, 2);
  QCOMPARE(stable, 2);
}

void BallbotTest::lqrOfTheLinearisationBalancesFromFiveDegrees() {
  // The discrete LQR of the RK4 map at upright, with the thesis' weights (Q of eq. 5.19's
  // experiment, R = C = 0.001 I), as a = -K s on the nonlinear model from 5 deg of tilt: it must
  // keep both tilts inside 20 deg for 5 s and bring them near 0 (the closed loop's slowest mode
  // decays well within 5 s; 0.1 deg leaves room for it).
  const Ballbot plant(ThesisParameters());
  const LinearisedStep linear = LineariseStep(plant, Eigen::VectorXd::Zero(Ballbot::kStateDim),
                                              Eigen::VectorXd::Zero(Ballbot::kActionDim));
  Eigen::VectorXd q(10);
  q << 1000, 50, 100, 50, 20, 10, 20, 10, 20, 10;
  const Eigen::MatrixXd K =
      DiscreteLqrGain(linear.A, linear.B, q.asDiagonal(), 0.001 * Eigen::Matrix3d::Identity());
  QCOMPARE(K.rows(), 3);
  const double radius = (linear.A - linear.B * K).eigenvalues().cwiseAbs().maxCoeff();
  qInfo("closed-loop spectral radius %.6f per step", radius);
  QVERIFY(radius < 1.0);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(Ballbot::kStateDim);
  plant.TestRunInitialState(s.data());
  Rng rng(0);
  double largest_tilt = 0.0;
  for (int step = 0; step < 500; ++step) {
    const Eigen::VectorXd a = -K * s;
    Eigen::VectorXd next(Ballbot::kStateDim);
    QVERIFY2(plant.Step(s.data(), a.data(), next.data(), rng), qPrintable(QString::number(step)));
    s = next;
    largest_tilt = std::max({largest_tilt, std::abs(s[Ballbot::kPhiX]), std::abs(s[Ballbot::kPhiY])});
  }
  qInfo("largest tilt %.2f deg; after 5 s phi_x %.4f deg, phi_y %.4f deg", largest_tilt / kDegree,
        s[Ballbot::kPhiX] / kDegree, s[Ballbot::kPhiY] / kDegree);
  QVERIFY(std::abs(s[Ballbot::kPhiX]) < 0.1 * kDegree);
  QVERIFY(std::abs(s[Ballbot::kPhiY]) < 0.1 * kDegree);
}

void BallbotTest::stepBatchMatchesStep() {
  // 21 particles (two full lanes of 8 and a padded chunk): the batch path uses VectorSinCos
  // (a few ulp from std::sin), so states agree to ~1e-13 relative after one step.
  const Ballbot plant(ThesisParameters());
  Rng rng(3);
  const int count = 21;
  std::vector<double> s(Ballbot::kStateDim * count), a(Ballbot::kActionDim * count);
  std::vector<State> one(count);
  std::vector<Torques> torque(count);
  for (int i = 0; i < count; ++i) {
    one[i] = RandomState(rng);
    for (int c = 0; c < Ballbot::kStateDim; ++c) s[c * count + i] = one[i][c];
    for (int j = 0; j < Ballbot::kActionDim; ++j) {
      torque[i][j] = 2.0 * Uniform01(rng) - 1.0;
      a[j * count + i] = torque[i][j];
    }
  }
  std::vector<double> batch(s.size());
  plant.StepBatch(s.data(), a.data(), count, batch.data(), rng);
  for (int i = 0; i < count; ++i) {
    State next;
    plant.Step(one[i].data(), torque[i].data(), next.data(), rng);
    for (int c = 0; c < Ballbot::kStateDim; ++c) {
      const double expected = next[c];
      QVERIFY2(std::abs(batch[c * count + i] - expected) <= 1e-12 * (1.0 + std::abs(expected)),
               qPrintable(QString::asprintf("particle %d component %d: %.17g vs %.17g", i, c,
                                            batch[c * count + i], expected)));
    }
  }
}

void BallbotTest::failsBeyondTwentyDegreesAndOnNonFiniteStates() {
  const Ballbot plant(ThesisParameters());
  State s{};
  QVERIFY(!plant.IsFailure(s.data()));
  s[Ballbot::kPhiX] = 19.9 * kDegree;
  QVERIFY(!plant.IsFailure(s.data()));
  s[Ballbot::kPhiX] = 20.1 * kDegree;
  QVERIFY(plant.IsFailure(s.data()));
  s[Ballbot::kPhiX] = 0.0;
  s[Ballbot::kPhiY] = -20.1 * kDegree;
  QVERIFY(plant.IsFailure(s.data()));
  s[Ballbot::kPhiY] = 0.0;
  // Yaw and the ball's roll are free.
  s[Ballbot::kPhiZ] = 3.0;
  s[Ballbot::kThetaX] = 40.0;
  QVERIFY(!plant.IsFailure(s.data()));
  for (int k = 0; k < Ballbot::kStateDim; ++k) {
    State bad{};
    bad[k] = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(plant.IsFailure(bad.data()));
    std::vector<char> failed(1);
    plant.IsFailureBatch(bad.data(), 1, failed.data());
    QCOMPARE(failed[0], char(1));
  }
  // A diverging state does not crash the batch path: NaN in, NaN out, failure reported.
  std::vector<double> batch(Ballbot::kStateDim, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> next(Ballbot::kStateDim);
  const double a[3] = {0.0, 0.0, 0.0};
  Rng rng(0);
  plant.StepBatch(batch.data(), a, 1, next.data(), rng);
  QVERIFY(plant.IsFailure(next.data()));
}

void BallbotTest::namesUnitsAndTask() {
  const Ballbot plant;
  const std::vector<std::string> names = plant.state_names();
  QCOMPARE(int(names.size()), Ballbot::kStateDim);
  QCOMPARE(names[Ballbot::kPhiX], std::string("phi_x"));
  QCOMPARE(names[Ballbot::kThetaYDot], std::string("theta_y_dot"));
  QCOMPARE(int(plant.state_units().size()), Ballbot::kStateDim);
  QCOMPARE(plant.action_units()[0], std::string("N m"));
  const PlantTask task = plant.task();
  QCOMPARE(int(task.success_bounds.size()), 2);
  // The test run starts tilted 5 deg in all, at rest.
  State s;
  plant.TestRunInitialState(s.data());
  double out[3];
  plant.Outputs(s.data(), nullptr, out);
  QVERIFY(std::abs(out[2] / kDegree - 5.0) < 0.01);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::BallbotTest)
#include "ballbot_test.moc"
