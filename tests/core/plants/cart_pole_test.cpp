// The cart-pole of SPEC.md 3.1: the corrected equations of motion proven by physics invariants
// (energy, power balance, Euler-Lagrange residuals, momentum), RK4's order, the vectorised
// StepBatch, the sign convention, and the LQR gain of SPEC.md 3.1 balancing the pole.

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "plants/cart_pole.h"
#include "policies/linear_gaussian_policy.h"
#include "rewards/absolute_reward.h"
#include "rollout/episode.h"

namespace bps {
namespace {

using State = CartPole::State;

CartPoleParameters Frictionless() {
  CartPoleParameters p;
  p.cart_friction = 0.0;
  return p;
}

State RandomState(Rng& rng) {
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); };
  return {uniform(-std::numbers::pi, std::numbers::pi), uniform(-6.0, 6.0), uniform(-1.0, 1.0),
          uniform(-3.0, 3.0)};
}

State Advance(const State& s, const State& direction, double h) {
  State out;
  for (int k = 0; k < 4; ++k) out[k] = s[k] + h * direction[k];
  return out;
}

// d/dh E(s + h f) at h = 0 by central differences with one Richardson step: error O(h^4) from
// truncation plus ~eps |E| / h from rounding; with h = 1e-3 |f| both are below 1e-11 |f| here.
double DirectionalDerivative(const CartPole& plant, const State& s, const State& f) {
  double norm = 0.0;
  for (double x : f) norm += x * x;
  norm = std::sqrt(norm);
  if (norm == 0.0) return 0.0;
  State unit;
  for (int k = 0; k < 4; ++k) unit[k] = f[k] / norm;
  auto central = [&](double h) {
    return (plant.Energy(Advance(s, unit, h)) - plant.Energy(Advance(s, unit, -h))) / (2.0 * h);
  };
  const double h = 1e-3;
  return norm * (4.0 * central(h / 2.0) - central(h)) / 3.0;
}

// Largest |E(t) - E(0)| over a free swing of `seconds` at time step dt (b = 0, a = 0).
double EnergyDrift(double dt, double seconds, const State& start, double* largest_rate) {
  CartPoleParameters parameters = Frictionless();
  parameters.dt = dt;
  const CartPole plant(parameters);
  Rng rng(0);
  State s = start;
  const double e0 = plant.Energy(s);
  double drift = 0.0;
  *largest_rate = 0.0;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  const double a = 0.0;
  for (int i = 0; i < steps; ++i) {
    State next;
    plant.Step(s.data(), &a, next.data(), rng);
    s = next;
    drift = std::max(drift, std::abs(plant.Energy(s) - e0));
    *largest_rate = std::max(*largest_rate, std::abs(s[CartPole::kPhiDot]));
  }
  return drift;
}

// The discrete-time linearisation of Step at the upright equilibrium (central differences of
// the RK4 map; it is smooth, so h = 1e-6 gives ~1e-10 accuracy).
void LinearisedStep(const CartPole& plant, Eigen::Matrix4d& A, Eigen::Vector4d& B) {
  Rng rng(0);
  const double h = 1e-6;
  const double zero_state[4] = {0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 4; ++k) {
    double plus[4] = {0.0, 0.0, 0.0, 0.0}, minus[4] = {0.0, 0.0, 0.0, 0.0};
    plus[k] = h;
    minus[k] = -h;
    const double a = 0.0;
    double next_plus[4], next_minus[4];
    plant.Step(plus, &a, next_plus, rng);
    plant.Step(minus, &a, next_minus, rng);
    for (int i = 0; i < 4; ++i) A(i, k) = (next_plus[i] - next_minus[i]) / (2.0 * h);
  }
  const double a_plus = h, a_minus = -h;
  double next_plus[4], next_minus[4];
  plant.Step(zero_state, &a_plus, next_plus, rng);
  plant.Step(zero_state, &a_minus, next_minus, rng);
  for (int i = 0; i < 4; ++i) B(i) = (next_plus[i] - next_minus[i]) / (2.0 * h);
}

// SPEC.md 3.1: theta for a = theta^T s.
const Eigen::Vector4d kSpecLqrGain(73.8, 15.8, 10.9, 12.7);

}  // namespace

class CartPoleTest : public QObject {
  Q_OBJECT

 private slots:
  void energyConservedWithoutFrictionOrForce();
  void horizontalMomentumConservedWithoutFrictionOrForce();
  void energyRateIsInputPower();
  void eulerLagrangeResidualsVanish();
  void stepBatchEqualsStep();
  void stepBatchSpecialStates();
  void stepBatchIsIndependentOfPosition();
  void signConvention();
  void initialStateDistribution();
  void failureOnNonFiniteState();
  void lqrGainOfSpecIsTheDiscreteLqr();
  void lqrGainBalancesThePole();
};

void CartPoleTest::energyConservedWithoutFrictionOrForce() {
  // A large swing: released at phi = 0.3 rad from upright the pole falls through the bottom and
  // swings nearly over the top again, phi_dot peaking near 12 rad/s. With b = 0 and a = 0 the
  // exact flow conserves E, so RK4's energy error is its global error, C dt^4 over the run.
  const State start = {0.3, 0.0, 0.0, 0.0};
  const double seconds = 10.0;
  double rate_coarse = 0.0, rate_fine = 0.0;
  const double coarse = EnergyDrift(0.01, seconds, start, &rate_coarse);
  const double fine = EnergyDrift(0.005, seconds, start, &rate_fine);
  const CartPole plant(Frictionless());
  const double scale = plant.parameters().pole_mass * plant.parameters().gravity *
                       0.5 * plant.parameters().pole_length;  // m g l / 2, the energy scale
  qInfo("max |dE| / (m g l/2): dt 0.01 %.3g, dt 0.005 %.3g, ratio %.2f, peak phi_dot %.1f",
        coarse / scale, fine / scale, coarse / fine, rate_coarse);
  // Bound: a local error of about (w dt)^5 / 120 of the energy scale per step, w the fastest
  // rate of the motion (peak phi_dot), accumulated over T / dt steps: (w dt)^4 w T / 120.
  const double w = rate_coarse;
  const double bound = std::pow(w * 0.01, 4) * w * seconds / 120.0;
  QVERIFY2(coarse / scale < bound,
           qPrintable(QString::asprintf("drift %.3g, bound %.3g", coarse / scale, bound)));
  // Convergence: RK4 is fourth order, so halving dt must divide the error by at least about
  // 2^4 (observed order >= 3.5). That shows the drift is truncation error, not a defect of the
  // equations, which would leave an energy change that does not shrink with dt. (On this
  // periodic orbit RK4's dt^4 energy term oscillates and the secular drift falls like dt^5: the
  // measured order is 4.9, so no upper limit is asserted.)
  const double order = std::log2(coarse / fine);
  QVERIFY2(order > 3.5, qPrintable(QString::asprintf("observed order %.2f", order)));
}

void CartPoleTest::horizontalMomentumConservedWithoutFrictionOrForce() {
  // With no horizontal external force dL/dp = 0, so p_x = dL/dp_dot = (M + m) p_dot +
  // (m l / 2) cos(phi) phi_dot is conserved by the exact flow. It is not linear in the state,
  // so RK4 does not conserve it exactly: it drifts like the energy, O(dt^4). Starting from rest
  // p_x = 0; the bound has the energy bound's form relative to the momentum scale
  // (M + m) sqrt(g l).
  const CartPole plant(Frictionless());
  const CartPoleParameters& p = plant.parameters();
  Rng rng(0);
  State s = {0.3, 0.0, 0.0, 0.0};
  const double a = 0.0;
  double worst = 0.0, fastest = 0.0;
  for (int i = 0; i < 1000; ++i) {
    State next;
    plant.Step(s.data(), &a, next.data(), rng);
    s = next;
    const double momentum = (p.cart_mass + p.pole_mass) * s[CartPole::kPDot] +
                            0.5 * p.pole_mass * p.pole_length * std::cos(s[CartPole::kPhi]) *
                                s[CartPole::kPhiDot];
    worst = std::max(worst, std::abs(momentum));
    fastest = std::max(fastest, std::abs(s[CartPole::kPhiDot]));
  }
  const double scale = (p.cart_mass + p.pole_mass) * std::sqrt(p.gravity * p.pole_length);
  const double bound = std::pow(fastest * p.dt, 4) * fastest * 10.0 / 120.0;
  QVERIFY2(worst / scale < bound,
           qPrintable(QString::asprintf("momentum drift %.3g, bound %.3g", worst / scale, bound)));
}

void CartPoleTest::energyRateIsInputPower() {
  // dE/dt = grad E . f(s, a) must equal the power of the external forces on the cart,
  // (a - b p_dot) p_dot, at any state: the friction removes b p_dot^2, the force adds a p_dot.
  const CartPole plant;  // b = 0.1
  const double b = plant.parameters().cart_friction;
  Rng rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    const State s = RandomState(rng);
    const double a = -20.0 + 40.0 * Uniform01(rng);
    const State f = plant.Derivative(s, a);
    const double rate = DirectionalDerivative(plant, s, f);
    const double power = (a - b * s[CartPole::kPDot]) * s[CartPole::kPDot];
    // Relative to the size of the terms that must cancel: |grad E| |f| bounds every term.
    double scale = 0.0;
    for (double x : f) scale += x * x;
    scale = std::sqrt(scale) * (1.0 + std::abs(plant.Energy(s)));
    QVERIFY2(std::abs(rate - power) <= 1e-9 * scale,
             qPrintable(QString::asprintf("dE/dt %.12g, power %.12g, scale %.3g", rate, power,
                                          scale)));
  }
}

void CartPoleTest::eulerLagrangeResidualsVanish() {
  // The Lagrangian from first principles: the pole's centre of mass sits at
  // (p + (l/2) sin phi, (l/2) cos phi) (phi > 0 leans toward +p), its inertia about the centre is
  // m l^2 / 12, so T = 1/2 (M+m) p_dot^2 + 1/2 m l cos(phi) p_dot phi_dot + m l^2 phi_dot^2 / 6
  // and V = m g (l/2) cos(phi). The Euler-Lagrange equations with the generalised force
  // a - b p_dot on p and none on phi:
  //   (M+m) p_dd + (m l/2)(cos(phi) phi_dd - sin(phi) phi_dot^2) = a - b p_dot,
  //   (m l/2) cos(phi) p_dd + (m l^2/3) phi_dd - (m g l/2) sin(phi) = 0.
  // Two equations in the two accelerations: zero residuals prove Derivative's equations.
  const CartPole plant;
  const CartPoleParameters& p = plant.parameters();
  const double m = p.pole_mass, total = p.cart_mass + p.pole_mass, l = p.pole_length;
  Rng rng(43);
  for (int trial = 0; trial < 200; ++trial) {
    const State s = RandomState(rng);
    const double a = -20.0 + 40.0 * Uniform01(rng);
    const State f = plant.Derivative(s, a);
    QCOMPARE(f[CartPole::kPhi], s[CartPole::kPhiDot]);
    QCOMPARE(f[CartPole::kP], s[CartPole::kPDot]);
    const double phi = s[CartPole::kPhi], phi_dot = s[CartPole::kPhiDot];
    const double p_dot = s[CartPole::kPDot];
    const double phi_dd = f[CartPole::kPhiDot], p_dd = f[CartPole::kPDot];
    const double force = a - p.cart_friction * p_dot;
    const double terms_p[] = {total * p_dd, 0.5 * m * l * std::cos(phi) * phi_dd,
                              0.5 * m * l * std::sin(phi) * phi_dot * phi_dot, force};
    const double terms_phi[] = {0.5 * m * l * std::cos(phi) * p_dd, m * l * l / 3.0 * phi_dd,
                                0.5 * m * p.gravity * l * std::sin(phi)};
    const double residual_p = terms_p[0] + terms_p[1] - terms_p[2] - terms_p[3];
    const double residual_phi = terms_phi[0] + terms_phi[1] - terms_phi[2];
    double scale_p = 0.0, scale_phi = 0.0;
    for (double t : terms_p) scale_p += std::abs(t);
    for (double t : terms_phi) scale_phi += std::abs(t);
    // Rounding only: a few ulps of the largest term.
    QVERIFY2(std::abs(residual_p) <= 1e-13 * scale_p, qPrintable(QString::number(residual_p)));
    QVERIFY2(std::abs(residual_phi) <= 1e-13 * scale_phi,
             qPrintable(QString::number(residual_phi)));
  }
}

void CartPoleTest::stepBatchEqualsStep() {
  // The vectorised StepBatch (lanes of 8 plus a scalar remainder) must agree with Step for every
  // particle. Both evaluate the same expressions; the vector path may round differently (e.g.
  // its own sin/cos), so agreement is to 1e-12 of each component's size, not bit for bit.
  const CartPole plant;
  Rng rng(44);
  for (int count : {1, 3, 7, 8, 13, 16, 29, 100}) {
    std::vector<double> s(4 * count), a(count), batch(4 * count);
    for (int i = 0; i < count; ++i) {
      const State one = RandomState(rng);
      for (int k = 0; k < 4; ++k) s[k * count + i] = one[k];
      a[i] = -20.0 + 40.0 * Uniform01(rng);
    }
    plant.StepBatch(s.data(), a.data(), count, batch.data(), rng);
    for (int i = 0; i < count; ++i) {
      const double one[4] = {s[i], s[count + i], s[2 * count + i], s[3 * count + i]};
      double next[4];
      plant.Step(one, &a[i], next, rng);
      for (int k = 0; k < 4; ++k) {
        const double value = batch[k * count + i];
        QVERIFY2(std::abs(value - next[k]) <= 1e-12 * std::max(1.0, std::abs(next[k])),
                 qPrintable(QString::asprintf("count %d particle %d component %d: %.17g vs %.17g",
                                              count, i, k, value, next[k])));
      }
    }
  }
}

void CartPoleTest::stepBatchSpecialStates() {
  // Lanes that share a chunk must not affect each other: a NaN or infinite particle gives a
  // non-finite result for itself only (the plant's failure test), and spun-round poles (|phi| up
  // to 1e4 rad, and one beyond the vector sine's range, 2e5 rad) still agree with Step.
  const CartPole plant;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<State> states = {
      {0.1, 0.0, 0.0, 0.0},   {nan, 1.0, 0.0, 0.0},  {-0.2, 3.0, 0.5, -1.0}, {1e4, 2.0, 0.0, 0.0},
      {0.3, inf, 0.0, 0.0},   {-5e3, -4.0, 1.0, 2.0}, {2.5, 0.0, nan, 0.0},   {0.0, 0.0, 0.0, 0.0},
      {2e5, 1.0, 0.0, 0.0},   {0.05, 0.1, 0.2, 0.3}, {-3.0, 5.0, -1.0, 1.0}};
  const int count = static_cast<int>(states.size());
  std::vector<double> s(4 * count), a(count), batch(4 * count);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < 4; ++k) s[k * count + i] = states[i][k];
    a[i] = 3.0 - i;
  }
  Rng rng(0);
  plant.StepBatch(s.data(), a.data(), count, batch.data(), rng);
  for (int i = 0; i < count; ++i) {
    double next[4];
    plant.Step(states[i].data(), &a[i], next, rng);
    const bool finite_in = std::isfinite(states[i][0] + states[i][1] + states[i][2] + states[i][3]);
    double one_batch[4];
    for (int k = 0; k < 4; ++k) one_batch[k] = batch[k * count + i];
    QCOMPARE(plant.IsFailure(one_batch), !finite_in);
    if (!finite_in) continue;
    for (int k = 0; k < 4; ++k) {
      // Relative to the component's size: sin/cos of 1e4 differ from the library's by a few ulp
      // of the reduced argument.
      QVERIFY2(std::abs(one_batch[k] - next[k]) <= 1e-12 * std::max(1.0, std::abs(next[k])),
               qPrintable(QString::asprintf("particle %d component %d: %.17g vs %.17g", i, k,
                                            one_batch[k], next[k])));
    }
  }
}

void CartPoleTest::stepBatchIsIndependentOfPosition() {
  // A particle's next state must not depend on where it sits: in a whole chunk of 8, in a
  // padded short chunk (counts 1, 3, 13: lanes copied from the last particle), or alone. The
  // results are compared bit for bit, and nothing past the count may be written.
  const CartPole plant;
  Rng rng(45);
  const State probe = {0.07, -0.4, 0.3, 0.9};
  const double force = 5.5;
  double alone[4];
  {
    std::vector<double> s(probe.begin(), probe.end()), next(4);
    plant.StepBatch(s.data(), &force, 1, next.data(), rng);
    for (int k = 0; k < 4; ++k) alone[k] = next[k];
  }
  for (int count : {3, 8, 13, 100}) {
    for (int position : {0, count / 2, count - 1}) {
      std::vector<double> s(4 * count), a(count);
      for (int i = 0; i < count; ++i) {
        const State one = RandomState(rng);
        for (int k = 0; k < 4; ++k) s[k * count + i] = one[k];
        a[i] = -20.0 + 40.0 * Uniform01(rng);
      }
      for (int k = 0; k < 4; ++k) s[k * count + position] = probe[k];
      a[position] = force;
      constexpr double kGuard = -12345.0;
      std::vector<double> next(4 * count + 8, kGuard);
      plant.StepBatch(s.data(), a.data(), count, next.data(), rng);
      for (int k = 0; k < 4; ++k) {
        QVERIFY2(next[k * count + position] == alone[k],
                 qPrintable(QString::asprintf("count %d position %d component %d: %.17g vs %.17g",
                                              count, position, k, next[k * count + position],
                                              alone[k])));
      }
      for (int i = 4 * count; i < 4 * count + 8; ++i) QCOMPARE(next[i], kGuard);
    }
  }
}

void CartPoleTest::signConvention() {
  // phi > 0 leans toward +p: with no force a small positive phi falls further positive and the
  // reaction pushes the cart toward -p; a push toward +p tips the upright pole back (phi_dd < 0).
  const CartPole plant;
  const State leaning = {0.01, 0.0, 0.0, 0.0};
  const State f = plant.Derivative(leaning, 0.0);
  QVERIFY(f[CartPole::kPhiDot] > 0.0);
  QVERIFY(f[CartPole::kPDot] < 0.0);
  const State pushed = plant.Derivative({0.0, 0.0, 0.0, 0.0}, 1.0);
  QVERIFY(pushed[CartPole::kPhiDot] < 0.0);
  QVERIFY(pushed[CartPole::kPDot] > 0.0);
  // Linearised at upright: phi_dd = 6 (M+m) g phi / (l (4 (M+m) - 3 m)) = 39.24 phi; at
  // phi = 1e-6 the nonlinear terms are O(phi^3), so 1e-9 relative.
  const State tiny = plant.Derivative({1e-6, 0.0, 0.0, 0.0}, 0.0);
  const double coefficient = 6.0 * 1.0 * 9.81 / (0.6 * (4.0 * 1.0 - 3.0 * 0.5));
  QVERIFY(std::abs(tiny[CartPole::kPhiDot] / 1e-6 - coefficient) < 1e-9 * coefficient);
  // And it keeps falling over ten steps of RK4.
  Rng rng(0);
  State s = leaning;
  const double a = 0.0;
  for (int i = 0; i < 10; ++i) {
    State next;
    plant.Step(s.data(), &a, next.data(), rng);
    QVERIFY(next[CartPole::kPhi] > s[CartPole::kPhi]);
    s = next;
  }
}

void CartPoleTest::initialStateDistribution() {
  // eta: phi ~ U(-10 deg, 10 deg), p ~ U(-0.5, 0.5), velocities zero (SPEC.md 3.1). Every draw
  // in range; the sample variances within 4 SE of the uniform's h^2 / 3.
  const CartPole plant;
  Rng rng(45);
  const int n = 20000;
  const double phi_half = 10.0 * std::numbers::pi / 180.0, p_half = 0.5;
  double phi_sq = 0.0, p_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    State s;
    plant.SampleInitialState(s.data(), rng);
    QVERIFY(std::abs(s[CartPole::kPhi]) <= phi_half && std::abs(s[CartPole::kP]) <= p_half);
    QCOMPARE(s[CartPole::kPhiDot], 0.0);
    QCOMPARE(s[CartPole::kPDot], 0.0);
    phi_sq += s[CartPole::kPhi] * s[CartPole::kPhi];
    p_sq += s[CartPole::kP] * s[CartPole::kP];
  }
  // For U(-h, h): E[x^2] = h^2/3, Var[x^2] = h^4 (1/5 - 1/9) = 4 h^4 / 45.
  auto check = [n](double sum, double half) {
    const double se = std::sqrt(4.0 / 45.0) * half * half / std::sqrt(static_cast<double>(n));
    return std::abs(sum / n - half * half / 3.0) < 4.0 * se;
  };
  QVERIFY(check(phi_sq, phi_half));
  QVERIFY(check(p_sq, p_half));
}

void CartPoleTest::failureOnNonFiniteState() {
  const CartPole plant;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double fine[4] = {3.0, -50.0, 100.0, 20.0};  // far out, but finite: not the plant's call
  QVERIFY(!plant.IsFailure(fine));
  for (int k = 0; k < 4; ++k) {
    for (double bad : {nan, inf, -inf}) {
      double s[4] = {0.1, 0.0, 0.0, 0.0};
      s[k] = bad;
      QVERIFY(plant.IsFailure(s));
    }
  }
}

void CartPoleTest::lqrGainOfSpecIsTheDiscreteLqr() {
  // Solve the discrete Riccati equation for the RK4 map linearised at upright, with SPEC.md's
  // Q = diag(12, 1.25, 2, 0.25), R = 0.01 at dt = 0.01; a = theta^T s means theta = -K.
  const CartPole plant;
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
  LinearisedStep(plant, A, B);
  const Eigen::Matrix4d Q = Eigen::Vector4d(12.0, 1.25, 2.0, 0.25).asDiagonal();
  const double R = 0.01;
  Eigen::Matrix4d P = Q;
  Eigen::RowVector4d K = Eigen::RowVector4d::Zero();
  for (int iteration = 0; iteration < 100000; ++iteration) {
    K = (B.transpose() * P * A) / (R + B.dot(P * B));
    const Eigen::Matrix4d next = Q + A.transpose() * P * A - (A.transpose() * P * B) * K;
    const bool converged = (next - P).norm() <= 1e-13 * P.norm();
    P = next;
    if (converged) break;
  }
  K = (B.transpose() * P * A) / (R + B.dot(P * B));
  const Eigen::Vector4d theta = -K.transpose();
  qInfo("discrete LQR theta = (%.3f, %.3f, %.3f, %.3f); SPEC.md: (73.8, 15.8, 10.9, 12.7)",
        theta[0], theta[1], theta[2], theta[3]);
  // SPEC.md gives the gain as "about": dlqr on this map gives (72.45, 15.44, 10.92, 12.52), and
  // discretising the continuous cost instead (MATLAB's lqrd convention) gives (73.26, 15.63,
  // 11.06, 12.69); SPEC's figures sit within 3% of both. A wrong inertia, sign or friction in
  // the model moves them much more (a point-mass pole gives theta_phi = 61.6), so 4% per
  // component checks the linearisation without pretending to more precision than SPEC states.
  for (int k = 0; k < 4; ++k) {
    QVERIFY2(std::abs(theta[k] / kSpecLqrGain[k] - 1.0) < 0.04,
             qPrintable(QString::asprintf("component %d: %.3f vs %.1f", k, theta[k],
                                          kSpecLqrGain[k])));
  }
  // The closed loop with SPEC's gain is stable: spectral radius of A + B theta^T below 1.
  const Eigen::Matrix4d closed = A + B * kSpecLqrGain.transpose();
  const double radius = closed.eigenvalues().cwiseAbs().maxCoeff();
  qInfo("spectral radius with SPEC's gain: %.6f", radius);
  QVERIFY(radius < 1.0);
}

void CartPoleTest::lqrGainBalancesThePole() {
  // The nonlinear plant under a = theta^T s with SPEC's gain, noise-free, from phi = 10 deg:
  // it must stay inside the interval reward's box (|phi| <= 12 deg, |p| <= 1.5 m) for the whole
  // 10 s and end near upright. The spectral radius ~0.985 per step decays an error by
  // 0.985^1000 ~ 3e-7 over the run; 1e-3 rad and 1e-2 m leave room for the slowest mode.
  const CartPole plant;
  const LinearGaussianPolicy policy(4, 1, 2.0);
  const double twelve_degrees = 12.0 * std::numbers::pi / 180.0;
  const AbsoluteReward reward({3.0, 0.85, 0.0, 0.0}, {0.1},
                              StateBox{{{CartPole::kPhi, -twelve_degrees, twelve_degrees},
                                        {CartPole::kP, -1.5, 1.5}}});
  EpisodeModel model;
  model.plant = &plant;
  model.policy = &policy;
  model.reward = &reward;
  model.horizon = 1000;
  model.gamma = 0.99;
  const double start[4] = {10.0 * std::numbers::pi / 180.0, 0.0, 0.0, 0.0};
  SimulateOptions options;
  options.noise_free = true;
  options.initial_state = start;
  Rng rng(0);
  const Trajectory trajectory = SimulateEpisode(model, kSpecLqrGain.data(), rng, options);
  QCOMPARE(trajectory.failed_at, 0);
  QCOMPARE(trajectory.steps(), 1000);
  const double* last = &trajectory.states[4 * 999];
  qInfo("after 10 s: phi %.3g rad, p %.3g m", last[CartPole::kPhi], last[CartPole::kP]);
  QVERIFY(std::abs(last[CartPole::kPhi]) < 1e-3);
  QVERIFY(std::abs(last[CartPole::kP]) < 1e-2);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::CartPoleTest)
#include "cart_pole_test.moc"
