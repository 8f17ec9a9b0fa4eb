// Settling time and overshoot against a damped oscillator's closed form.

#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "metrics/regulation.h"

namespace bps {

class RegulationTest : public QObject {
  Q_OBJECT
 private slots:
  void dampedOscillatorMatchesItsClosedForm();
  void monotoneDecayHasNoOvershoot();
  void unsettledAndDegenerateSignals();
};

void RegulationTest::dampedOscillatorMatchesItsClosedForm() {
  // x(t) = x0 e^{-s t} (cos w t + (s / w) sin w t): released from rest at x0. Its first
  // excursion past zero peaks at t = pi / w with x = -x0 e^{-s pi / w}, so the overshoot is
  // e^{-s pi / w}. Sampled at 1e-4 s the sampled peak is within (w dt)^2 / 2 ~ 1e-6 of it.
  const double x0 = 0.0873, s = 1.5, w = 6.0, dt = 1e-4;
  std::vector<double> x;
  for (int k = 0; k < 100000; ++k) {
    const double t = k * dt;
    x.push_back(x0 * std::exp(-s * t) * (std::cos(w * t) + s / w * std::sin(w * t)));
  }
  const RegulationFigures figures = Regulation(x, dt);
  QVERIFY(std::abs(figures.overshoot - std::exp(-s * std::numbers::pi / w)) < 1e-5);
  QVERIFY(figures.settled);
  // The envelope x0 sqrt(1 + (s/w)^2) e^{-s t} reaches 2% of x0 at t_env; the signal's own last
  // exit from the band comes before it, by less than a half period pi / w.
  const double envelope = std::log(std::sqrt(1.0 + s * s / (w * w)) / 0.02) / s;
  QVERIFY(figures.settling_time <= envelope);
  QVERIFY(figures.settling_time > envelope - std::numbers::pi / w);
  // And exactly: after it every sample is inside the band, the one before is outside.
  const int k = static_cast<int>(std::lround(figures.settling_time / dt));
  QVERIFY(std::abs(x[k - 1]) > 0.02 * x0);
  for (int j = k; j < static_cast<int>(x.size()); ++j) QVERIFY(std::abs(x[j]) <= 0.02 * x0);
}

void RegulationTest::monotoneDecayHasNoOvershoot() {
  // x = -2 e^{-t}: from below, no crossing; 2% at t = ln 50 = 3.912 s (within one sample).
  std::vector<double> x;
  const double dt = 0.01;
  for (int k = 0; k < 1000; ++k) x.push_back(-2.0 * std::exp(-k * dt));
  const RegulationFigures figures = Regulation(x, dt);
  QCOMPARE(figures.overshoot, 0.0);
  QVERIFY(figures.settled);
  QVERIFY(std::abs(figures.settling_time - std::log(50.0)) <= dt);
}

void RegulationTest::unsettledAndDegenerateSignals() {
  QVERIFY(!Regulation({}, 0.01).settled);
  QVERIFY(!Regulation({0.0, 0.1, 0.0}, 0.01).settled);
  // Still outside the band at the end, or a NaN at the end: not settled.
  QVERIFY(!Regulation({1.0, 0.5, 0.3}, 0.01).settled);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const RegulationFigures diverged = Regulation({1.0, 0.001, nan}, 0.01);
  QVERIFY(!diverged.settled);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::RegulationTest)
#include "regulation_test.moc"
