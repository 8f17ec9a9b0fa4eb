// The PD-type fuzzy controller of thesis 5.1 (core/policies/fuzzy_pd_policy.h): its output
// against values computed by hand from the memberships, rule weights and centre of gravity; the
// rule base at the membership peaks; the literal nine-rule inference; exact oddness; the sign
// convention through the state; analytic derivatives and grad log h against central
// differences; parameter validation; and a noise-free closed loop on the cart-pole.

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "plants/cart_pole.h"
#include "policies/fuzzy_pd_policy.h"
#include "rewards/interval_reward.h"
#include "rollout/episode.h"
#include "rollout/random.h"

namespace bps {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kE = kPi / 2.0;  // error universe
constexpr double kD = kPi / 4.0;  // rate universe
constexpr double kC = 10.0;       // consequent

double Radians(double degrees) { return degrees * kPi / 180.0; }

// The inference of thesis 5.1 written out literally, independent of the code under test (which
// uses the closed form): three triangular memberships per input with peaks at -U, 0, U and
// half-width U, the input clamped to the universe; nine rules of table 5.1; product inference;
// centre of gravity sum w b / sum w.
double LiteralInference(double k_e, double k_d, double e, double e_dot) {
  const double rule[3][3] = {{kC, kC, 0.0}, {kC, 0.0, -kC}, {0.0, -kC, -kC}};
  auto memberships = [](double x, double universe, double mu[3]) {
    x = std::clamp(x, -universe, universe);
    for (int i = 0; i < 3; ++i) {
      const double peak = (i - 1) * universe;
      mu[i] = std::max(0.0, 1.0 - std::abs(x - peak) / universe);
    }
  };
  double mu_e[3], mu_d[3];
  memberships(k_e * e, kE, mu_e);
  memberships(k_d * e_dot, kD, mu_d);
  double numerator = 0.0, denominator = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double w = mu_e[i] * mu_d[j];
      numerator += w * rule[i][j];
      denominator += w;
    }
  }
  return numerator / denominator;
}

double LogDensity(const FuzzyPdPolicy& policy, double k_e, double k_d, double e, double e_dot,
                  double action) {
  const double sigma = policy.noise_sd();
  const double z = (action - policy.Output(k_e, k_d, e, e_dot)) / sigma;
  return -0.5 * z * z - std::log(sigma) - 0.5 * std::log(2.0 * kPi);
}

// True when the normalised input v = x / universe is within `margin` of a kink of u (the
// cell boundary at 0 and the saturation at +-1), where a finite difference straddles two
// pieces.
bool NearKink(double v, double margin) {
  return std::abs(v) < margin || std::abs(std::abs(v) - 1.0) < margin;
}

QString Describe(double k_e, double k_d, double e, double e_dot) {
  return QString::asprintf("k_e %.17g k_d %.17g e %.17g e_dot %.17g", k_e, k_d, e, e_dot);
}

}  // namespace

class FuzzyPdPolicyTest : public QObject {
  Q_OBJECT

 private slots:
  void outputMatchesHandCalculation_data();
  void outputMatchesHandCalculation();
  void ruleBaseAtMembershipPeaks();
  void outputMatchesLiteralInference();
  void nonFiniteStateGivesNan();
  void outputIsExactlyOdd();
  void poleLeaningTowardPlusPPushesTowardPlusP();
  void meanReadsNegatedStateComponents();
  void derivativesMatchCentralDifferences();
  void gradLogDensityMatchesCentralDifferences();
  void fastPathsMatchDefaultImplementations();
  void constructorRejectsInvalidParameters_data();
  void constructorRejectsInvalidParameters();
  void closedLoopBalancesCartPole();
  void closedLoopBelowCriticalGainFalls();
  void parameterUnits();
};

void FuzzyPdPolicyTest::outputMatchesHandCalculation_data() {
  QTest::addColumn<double>("k_e");
  QTest::addColumn<double>("k_d");
  QTest::addColumn<double>("e");
  QTest::addColumn<double>("e_dot");
  QTest::addColumn<double>("u");
  QTest::addColumn<double>("du_dk_e");
  QTest::addColumn<double>("du_dk_d");

  // E = pi/2, D = pi/4, C = 10; a = k_e e / E, b = k_d e_dot / D. Memberships on [0, 1]:
  // mu_Z = 1 - a, mu_P = a; on [-1, 0): mu_N = -a, mu_Z = 1 + a. Rule weight w = mu_e mu_e_dot;
  // COG u = sum w b_rule / sum w (sum w = 1 in every case below). Derivatives: du/da from the
  // membership slopes (+-1), then du/dk_e = du/da * e / E and du/dk_d = du/db * e_dot / D.

  // Origin: mu_Z = 1 for both inputs; only Z-Z (C_0 = 0) fires with w = 1: u = 0. e = e_dot = 0
  // make both derivatives 0.
  QTest::newRow("origin") << 2.0 << 1.0 << 0.0 << 0.0 << 0.0 << 0.0 << 0.0;

  // One cell, both inputs positive: x = 2 pi/16 = pi/8, a = 1/4; y = 0.5 pi/4 = pi/8, b = 1/2.
  // e: Z 0.75, P 0.25; e_dot: Z 0.5, P 0.5. Weights Z-Z 0.375 (0), Z-P 0.375 (-10),
  // P-Z 0.125 (-10), P-P 0.125 (-10): u = -(3.75 + 1.25 + 1.25) = -6.25.
  // du/da = 10 [(-1)(0.5)(0) + (-1)(0.5)(-1) + (1)(0.5)(-1) + (1)(0.5)(-1)] = -5, times
  // e / E = 1/8: -0.625. du/db = 10 [0.75 (-1)(0) + 0.75 (1)(-1) + 0.25 (-1)(-1) +
  // 0.25 (1)(-1)] = -7.5, times e_dot / D = 1: -7.5.
  QTest::newRow("cell Z-P x Z-P") << 2.0 << 0.5 << kPi / 16.0 << kPi / 4.0 << -6.25 << -0.625
                                  << -7.5;

  // Opposite signs: a = 1/2 (e = pi/4), b = -1/4 (e_dot = -pi/16). e: Z 0.5, P 0.5; e_dot:
  // N 0.25, Z 0.75. Weights Z-N 0.125 (+10), Z-Z 0.375 (0), P-N 0.125 (C_0 = 0),
  // P-Z 0.375 (-10): u = 1.25 - 3.75 = -2.5. du/da = 10 [(-1)(0.25)(1) + (-1)(0.75)(0) +
  // (1)(0.25)(0) + (1)(0.75)(-1)] = -10, times e / E = 0.5: -5. du/db (N-Z slopes -1, +1) =
  // 10 [0.5 (-1)(1) + 0.5 (1)(0) + 0.5 (-1)(0) + 0.5 (1)(-1)] = -10, times e_dot / D = -0.25:
  // 2.5.
  QTest::newRow("cell Z-P x N-Z") << 1.0 << 1.0 << kPi / 4.0 << -kPi / 16.0 << -2.5 << -5.0
                                  << 2.5;

  // Both negative: a = -1/2, b = -1/2. e: N 0.5, Z 0.5; e_dot: N 0.5, Z 0.5. Weights 0.25 each:
  // N-N +10, N-Z +10, Z-N +10, Z-Z 0: u = 7.5. du/da = 10 [(1)(0.5)(0) + (1)(0.5)(1) +
  // (-1)(0.5)(1) + (-1)(0.5)(1)] = -5 (Z slope +1, N slope -1 on this cell), times e / E = -0.5:
  // 2.5; du/dk_d the same by symmetry of the cell: 2.5.
  QTest::newRow("cell N-Z x N-Z") << 1.0 << 1.0 << -kPi / 4.0 << -kPi / 8.0 << 7.5 << 2.5 << 2.5;

  // Saturation corners: x >= E and y >= D give mu_P = 1 for both, only the corner rule fires
  // (w = 1), and du/dx = du/dy = 0.
  QTest::newRow("corner P-P") << 1.0 << 1.0 << 2.0 << 1.0 << -10.0 << 0.0 << 0.0;
  QTest::newRow("corner N-N") << 1.0 << 1.0 << -2.0 << -1.0 << 10.0 << 0.0 << 0.0;
  QTest::newRow("corner P-N") << 1.0 << 1.0 << 2.0 << -1.0 << 0.0 << 0.0 << 0.0;
  QTest::newRow("corner N-P") << 1.0 << 1.0 << -2.0 << 1.0 << 0.0 << 0.0 << 0.0;
  // Exactly at the corner x = E, y = D: the same rule; saturated by the header's convention
  // (the derivative toward increasing x), so the derivatives are 0.
  QTest::newRow("corner x = E, y = D") << 1.0 << 1.0 << kE << kD << -10.0 << 0.0 << 0.0;

  // On a membership boundary: x = 0 (the peak of Z, where the active cell changes) with
  // k_e = 0 and e = 1, so du/dk_e = du/dx * e sees the kink. b = 1/2 (e_dot = pi/8).
  // e: Z 1; e_dot: Z 0.5, P 0.5. Weights Z-Z 0.5 (0), Z-P 0.5 (-10): u = -5. du/da on the
  // side of increasing x (Z-P cell): 10 [(-1)(0.5)(0) + (-1)(0.5)(-1) + (1)(0.5)(-1) +
  // (1)(0.5)(-1)] = -5, so du/dk_e = -5 / E * 1 = -10/pi (the other side would give -20/pi).
  // du/db = 10 [1 (-1)(0) + 1 (1)(-1)] = -10, times e_dot / D = 1/2: -5.
  QTest::newRow("boundary x = 0") << 0.0 << 1.0 << 1.0 << kPi / 8.0 << -5.0 << -10.0 / kPi
                                  << -5.0;

  // On the boundary x = -E (the peak of N, not saturated on the side of increasing x), b = 1/2.
  // e: N 1, Z 0; e_dot: Z 0.5, P 0.5. Weights N-Z 0.5 (+10), N-P 0.5 (C_0 = 0): u = 5.
  // du/da (N-Z cell, Z slope +1, N slope -1) = 10 [(1)(0.5)(0) + (1)(0.5)(-1) + (-1)(0.5)(1) +
  // (-1)(0.5)(0)] = -10, times e / E = -1: 10. du/db = 10 [1 (-1)(1) + 1 (1)(0)] = -10, times
  // e_dot / D = 1/2: -5.
  QTest::newRow("boundary x = -E") << 1.0 << 1.0 << -kE << kPi / 8.0 << 5.0 << 10.0 << -5.0;

  // Its mirror x = +E is saturated: e: P 1; e_dot (b = -1/2): N 0.5, Z 0.5. Weights P-N 0.5
  // (C_0 = 0), P-Z 0.5 (-10): u = -5; du/dk_e = 0; du/db = 10 [1 (-1)(0) + 1 (1)(-1)] = -10,
  // times e_dot / D = -1/2: 5.
  QTest::newRow("boundary x = +E") << 1.0 << 1.0 << kE << -kPi / 8.0 << -5.0 << 0.0 << 5.0;
}

void FuzzyPdPolicyTest::outputMatchesHandCalculation() {
  QFETCH(double, k_e);
  QFETCH(double, k_d);
  QFETCH(double, e);
  QFETCH(double, e_dot);
  QFETCH(double, u);
  QFETCH(double, du_dk_e);
  QFETCH(double, du_dk_d);
  const FuzzyPdPolicy policy(FuzzyPdParameters{});
  double got_e = std::nan(""), got_d = std::nan("");
  const double got = policy.Output(k_e, k_d, e, e_dot, &got_e, &got_d);
  // The inputs are chosen so that a and b are exact binary fractions; what remains is the
  // rounding of pi in du/dk, a few ulps of values <= 10.
  const double tolerance = 1e-14;
  QVERIFY2(std::abs(got - u) <= tolerance, qPrintable(QString::asprintf("u %.17g", got)));
  QVERIFY2(std::abs(got_e - du_dk_e) <= tolerance,
           qPrintable(QString::asprintf("du/dk_e %.17g", got_e)));
  QVERIFY2(std::abs(got_d - du_dk_d) <= tolerance,
           qPrintable(QString::asprintf("du/dk_d %.17g", got_d)));
  // The derivative outputs are optional.
  QCOMPARE(policy.Output(k_e, k_d, e, e_dot), got);
}

void FuzzyPdPolicyTest::ruleBaseAtMembershipPeaks() {
  // At the peaks (a, b) in {-1, 0, 1}^2 one membership per input is 1, so exactly one rule fires
  // and u is its consequent: table 5.1 read back, rows e = N, Z, P, columns e_dot = N, Z, P.
  const double table[3][3] = {{10, 10, 0}, {10, 0, -10}, {0, -10, -10}};
  const FuzzyPdPolicy policy(FuzzyPdParameters{});
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double e = (i - 1) * kE;
      const double e_dot = (j - 1) * kD;
      QCOMPARE(policy.Output(1.0, 1.0, e, e_dot), table[i][j]);
      // A different consequent scales the table.
      FuzzyPdParameters scaled;
      scaled.consequent = 4.0;
      QCOMPARE(FuzzyPdPolicy(scaled).Output(1.0, 1.0, e, e_dot), 0.4 * table[i][j]);
    }
  }
}

void FuzzyPdPolicyTest::outputMatchesLiteralInference() {
  // The closed form of the header against the nine-rule inference, on random points that
  // cover every cell and the saturated regions.
  const FuzzyPdPolicy policy(FuzzyPdParameters{});
  Rng rng(51);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); };
  for (int n = 0; n < 20000; ++n) {
    const double k_e = uniform(-4.0, 4.0), k_d = uniform(-2.0, 2.0);
    const double e = uniform(-1.0, 1.0), e_dot = uniform(-1.5, 1.5);
    const double got = policy.Output(k_e, k_d, e, e_dot);
    const double expected = LiteralInference(k_e, k_d, e, e_dot);
    // Different evaluation orders of a bilinear form in values <= 10 and a COG denominator
    // that is 1 up to rounding: a few ulps of 10.
    QVERIFY2(std::abs(got - expected) <= 1e-14,
             qPrintable(Describe(k_e, k_d, e, e_dot) +
                        QString::asprintf(": %.17g vs %.17g", got, expected)));
  }
}

void FuzzyPdPolicyTest::nonFiniteStateGivesNan() {
  // A diverged state gives a NaN action rather than a plausible-looking saturated one.
  const FuzzyPdPolicy policy(FuzzyPdParameters{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  QVERIFY(std::isnan(policy.Output(1.0, 1.0, nan, 0.1)));
  QVERIFY(std::isnan(policy.Output(1.0, 1.0, 0.1, nan)));
  const double theta[2] = {2.0, 0.5};
  const double s[4] = {nan, 0.0, 0.0, 0.0};
  double a = 0.0;
  policy.Mean(theta, s, &a);
  QVERIFY(std::isnan(a));
  // An infinite error saturates: the corner rules of a saturated input.
  QCOMPARE(policy.Output(1.0, 1.0, std::numeric_limits<double>::infinity(), 0.0), -10.0);
}

void FuzzyPdPolicyTest::outputIsExactlyOdd() {
  const FuzzyPdPolicy policy(FuzzyPdParameters{});
  std::vector<double> grid;
  for (int i = -40; i <= 40; ++i) grid.push_back(i * 0.05);  // -2 .. 2, through 0 and beyond E
  for (double v : {kE, kD, kE / 3.0, 1e-300, 0.1 + 1e-17}) {
    grid.push_back(v);
    grid.push_back(-v);
  }
  for (double k_e : {0.0, 0.7, 1.0, 2.5, -1.3}) {
    for (double k_d : {0.0, 0.3, 1.0, -0.8}) {
      for (double e : grid) {
        for (double e_dot : grid) {
          const double plus = policy.Output(k_e, k_d, e, e_dot);
          const double minus = policy.Output(k_e, k_d, -e, -e_dot);
          // Exact: the memberships of -x are those of x mirrored bit for bit and the rule
          // terms are summed in the same order (fuzzy_pd_policy.cpp).
          QVERIFY2(minus == -plus, qPrintable(Describe(k_e, k_d, e, e_dot) +
                                              QString::asprintf(": %.17g vs %.17g", plus,
                                                                minus)));
        }
      }
    }
  }
}

void FuzzyPdPolicyTest::poleLeaningTowardPlusPPushesTowardPlusP() {
  // phi > 0 leans toward +p (SPEC.md 3.1); e = -phi < 0. The cart must be pushed toward +p,
  // u > 0, for any k_e > 0, whether or not the input saturates.
  const FuzzyPdPolicy policy(FuzzyPdParameters{});
  for (double k_e : {0.1, 0.5, 1.0, 2.0, 3.0, 10.0}) {
    for (double k_d : {0.0, 0.5, 1.0}) {
      for (double phi_degrees : {0.01, 1.0, 5.0, 12.0, 45.0, 120.0}) {
        const double s[4] = {Radians(phi_degrees), 0.0, 0.3, -0.2};
        const double theta[2] = {k_e, k_d};
        double a = 0.0;
        policy.Mean(theta, s, &a);
        QVERIFY2(a > 0.0, qPrintable(QString::asprintf("k_e %g phi %g deg: u %g", k_e,
                                                       phi_degrees, a)));
        // And the mirror image pushes toward -p.
        const double mirrored[4] = {-s[0], 0.0, 0.3, -0.2};
        double b = 0.0;
        policy.Mean(theta, mirrored, &b);
        QCOMPARE(b, -a);
      }
    }
  }
  // A pole falling toward +p (phi_dot > 0) at phi = 0 is pushed toward +p too when k_d > 0.
  const double s[4] = {0.0, 0.2, 0.0, 0.0};
  const double theta[2] = {2.0, 0.7};
  double a = 0.0;
  policy.Mean(theta, s, &a);
  QVERIFY(a > 0.0);
}

void FuzzyPdPolicyTest::meanReadsNegatedStateComponents() {
  // A 3-component state with e taken from component 2 and e_dot from component 0.
  FuzzyPdParameters p;
  p.state_dim = 3;
  p.error_index = 2;
  p.rate_index = 0;
  const FuzzyPdPolicy policy(p);
  QCOMPARE(policy.state_dim(), 3);
  QCOMPARE(policy.parameter_dim(), 2);
  QCOMPARE(policy.action_dim(), 1);
  QCOMPARE(policy.noise_sd(), 2.0);
  QCOMPARE(policy.parameter_names(), (std::vector<std::string>{"k_e", "k_d"}));
  const double s[3] = {0.3, 99.0, -0.2};
  const double theta[2] = {1.5, 0.8};
  double a = 0.0;
  policy.Mean(theta, s, &a);
  QCOMPARE(a, policy.Output(1.5, 0.8, 0.2, -0.3));
}

void FuzzyPdPolicyTest::derivativesMatchCentralDifferences() {
  const FuzzyPdPolicy policy(FuzzyPdParameters{});
  Rng rng(52);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); };
  const double h = 1e-5;
  int checked = 0, saturated = 0;
  for (int n = 0; n < 5000; ++n) {
    const double k_e = uniform(-4.0, 4.0), k_d = uniform(-2.0, 2.0);
    const double e = uniform(-1.0, 1.0), e_dot = uniform(-1.5, 1.5);
    // A step h in k_e moves a by h |e| / E <= 1e-5; keep 10 times that away from the kinks so
    // the difference stays on one piece.
    if (NearKink(k_e * e / kE, 1e-4) || NearKink(k_d * e_dot / kD, 1e-4)) continue;
    double du_dk_e = 0.0, du_dk_d = 0.0;
    policy.Output(k_e, k_d, e, e_dot, &du_dk_e, &du_dk_d);
    const double fd_e =
        (policy.Output(k_e + h, k_d, e, e_dot) - policy.Output(k_e - h, k_d, e, e_dot)) /
        (2.0 * h);
    const double fd_d =
        (policy.Output(k_e, k_d + h, e, e_dot) - policy.Output(k_e, k_d - h, e, e_dot)) /
        (2.0 * h);
    // Inside a cell u is bilinear in (a, b), so affine in each gain separately: the central
    // difference has no truncation error at all. What is left is rounding, about
    // 4 eps |u| / (2 h) = 4 * 2.2e-16 * 10 / 2e-5 ~ 4e-10; 1e-8 leaves a margin.
    QVERIFY2(std::abs(du_dk_e - fd_e) <= 1e-8,
             qPrintable(Describe(k_e, k_d, e, e_dot) +
                        QString::asprintf(": du/dk_e %.12g, fd %.12g", du_dk_e, fd_e)));
    QVERIFY2(std::abs(du_dk_d - fd_d) <= 1e-8,
             qPrintable(Describe(k_e, k_d, e, e_dot) +
                        QString::asprintf(": du/dk_d %.12g, fd %.12g", du_dk_d, fd_d)));
    ++checked;
    if (std::abs(k_e * e) > kE || std::abs(k_d * e_dot) > kD) ++saturated;
  }
  // Both regimes were exercised (about 80% of the points are checked).
  QVERIFY(checked > 3500);
  QVERIFY(saturated > 500 && checked - saturated > 500);
}

void FuzzyPdPolicyTest::gradLogDensityMatchesCentralDifferences() {
  FuzzyPdParameters p;
  p.sigma = 1.7;
  const FuzzyPdPolicy policy(p);
  Rng rng(53);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); };
  const double h = 1e-5;
  int checked = 0;
  for (int n = 0; n < 3000; ++n) {
    const double theta[2] = {uniform(-4.0, 4.0), uniform(-2.0, 2.0)};
    const double s[4] = {uniform(-1.0, 1.0), uniform(-1.5, 1.5), uniform(-1.0, 1.0),
                         uniform(-1.0, 1.0)};
    const double e = -s[0], e_dot = -s[1];
    if (NearKink(theta[0] * e / kE, 1e-4) || NearKink(theta[1] * e_dot / kD, 1e-4)) continue;
    double a = 0.0;
    policy.SampleAction(theta, s, &a, rng);
    // grad accumulates: start from a non-zero vector.
    double grad[2] = {0.25, -0.5};
    policy.AccumulateGradLogDensity(theta, s, &a, grad);
    grad[0] -= 0.25;
    grad[1] += 0.5;
    const double fd_e = (LogDensity(policy, theta[0] + h, theta[1], e, e_dot, a) -
                         LogDensity(policy, theta[0] - h, theta[1], e, e_dot, a)) /
                        (2.0 * h);
    const double fd_d = (LogDensity(policy, theta[0], theta[1] + h, e, e_dot, a) -
                         LogDensity(policy, theta[0], theta[1] - h, e, e_dot, a)) /
                        (2.0 * h);
    // log N(a; u, sigma^2) is quadratic in u and u is affine in each gain on a cell, so log h is
    // quadratic in each gain there and the central difference is exact but for rounding: the
    // log density (|log h| <~ 10) and u carry ~1e-14 absolute error, divided by 2 h = 2e-5
    // that is ~1e-9. The grad's own rounding is relative; 1e-7 (1 + |g|) leaves a margin.
    QVERIFY2(std::abs(grad[0] - fd_e) <= 1e-7 * (1.0 + std::abs(fd_e)),
             qPrintable(Describe(theta[0], theta[1], e, e_dot) +
                        QString::asprintf(": %.12g vs %.12g", grad[0], fd_e)));
    QVERIFY2(std::abs(grad[1] - fd_d) <= 1e-7 * (1.0 + std::abs(fd_d)),
             qPrintable(Describe(theta[0], theta[1], e, e_dot) +
                        QString::asprintf(": %.12g vs %.12g", grad[1], fd_d)));
    ++checked;
  }
  QVERIFY(checked > 2000);
}

void FuzzyPdPolicyTest::fastPathsMatchDefaultImplementations() {
  // The overrides of SampleAction and MeanBatch must give the base class' results (same draws
  // from the same seed). MeanBatch is Eigen's packet version of the same operations in the same
  // order: bit for bit here, a few ulps of 10 if a build contracts them into FMAs.
  const FuzzyPdPolicy policy(FuzzyPdParameters{});
  const Policy& base = policy;
  const double theta[2] = {2.2, 0.6};
  constexpr int kCount = 300;  // more than one of MeanBatch's 256-particle chunks
  Rng rng(54);
  std::vector<double> batch(4 * kCount);
  for (double& v : batch) v = -1.2 + 2.4 * Uniform01(rng);
  batch[3] = 0.0;              // on the kinks
  batch[kCount + 3] = 0.0;
  batch[5] = -batch[7];        // the same particle mirrored
  batch[kCount + 5] = -batch[kCount + 7];
  std::vector<double> fast(kCount), slow(kCount);
  policy.MeanBatch(theta, batch.data(), kCount, fast.data());
  base.Policy::MeanBatch(theta, batch.data(), kCount, slow.data());
  for (int i = 0; i < kCount; ++i) {
    QVERIFY2(std::abs(fast[i] - slow[i]) <= 1e-14,
             qPrintable(QString::asprintf("particle %d: %.17g vs %.17g", i, fast[i], slow[i])));
  }
  QCOMPARE(fast[5], -fast[7]);

  Rng rng_fast(55), rng_slow(55);
  for (int i = 0; i < kCount; ++i) {
    const double s[4] = {batch[i], batch[kCount + i], batch[2 * kCount + i],
                         batch[3 * kCount + i]};
    double a_fast = 0.0, a_slow = 0.0, mean = 0.0;
    policy.SampleAction(theta, s, &a_fast, rng_fast);
    base.Policy::SampleAction(theta, s, &a_slow, rng_slow);
    QCOMPARE(a_fast, a_slow);
    policy.Mean(theta, s, &mean);
    QVERIFY(a_fast != mean);  // noise was added
    policy.SampleAction(theta, s, &a_fast, rng_fast, /*noise_free=*/true);
    QCOMPARE(a_fast, mean);
  }
}

void FuzzyPdPolicyTest::constructorRejectsInvalidParameters_data() {
  QTest::addColumn<int>("field");
  QTest::addColumn<double>("value");
  QTest::addColumn<QString>("message");
  // field: 0 state_dim, 1 action_dim, 2 error_index, 3 rate_index, 4 sigma, 5 error_universe,
  // 6 rate_universe, 7 consequent.
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  QTest::newRow("state_dim 0") << 0 << 0.0 << "state_dim must be >= 1, got 0";
  QTest::newRow("action_dim 2") << 1 << 2.0 << "action_dim must be 1 (one fuzzy output), got 2";
  QTest::newRow("error_index 4") << 2 << 4.0 << "error_index must be in [0, 3], got 4";
  QTest::newRow("error_index -1") << 2 << -1.0 << "error_index must be in [0, 3], got -1";
  QTest::newRow("rate_index 4") << 3 << 4.0 << "rate_index must be in [0, 3], got 4";
  QTest::newRow("sigma 0") << 4 << 0.0 << "sigma must be finite and > 0, got 0";
  QTest::newRow("sigma -2") << 4 << -2.0 << "sigma must be finite and > 0, got -2";
  QTest::newRow("sigma inf") << 4 << inf << "sigma must be finite and > 0, got inf";
  QTest::newRow("sigma nan") << 4 << nan << "sigma must be finite and > 0, got nan";
  QTest::newRow("error_universe 0") << 5 << 0.0
                                    << "error_universe must be finite and > 0, got 0";
  QTest::newRow("error_universe inf") << 5 << inf
                                      << "error_universe must be finite and > 0, got inf";
  QTest::newRow("rate_universe -1") << 6 << -1.0
                                    << "rate_universe must be finite and > 0, got -1";
  QTest::newRow("consequent nan") << 7 << nan << "consequent must be finite, got nan";
}

void FuzzyPdPolicyTest::constructorRejectsInvalidParameters() {
  QFETCH(int, field);
  QFETCH(double, value);
  QFETCH(QString, message);
  FuzzyPdParameters p;
  switch (field) {
    case 0: p.state_dim = static_cast<int>(value); break;
    case 1: p.action_dim = static_cast<int>(value); break;
    case 2: p.error_index = static_cast<int>(value); break;
    case 3: p.rate_index = static_cast<int>(value); break;
    case 4: p.sigma = value; break;
    case 5: p.error_universe = value; break;
    case 6: p.rate_universe = value; break;
    default: p.consequent = value; break;
  }
  try {
    const FuzzyPdPolicy policy(p);
    QFAIL("accepted invalid parameters");
  } catch (const std::invalid_argument& error) {
    QCOMPARE(QString::fromStdString(error.what()), "FuzzyPdParameters: " + message);
  }
}

namespace {

struct ClosedLoop {
  Trajectory trajectory;
  double largest_phi = 0.0;  // max |phi| over the run (rad)
  double final_phi = 0.0;    // max |phi| over the last second (rad)
};

// 10 s noise-free from phi = 5 deg, everything else at rest; the interval reward of thesis 5.1
// (|phi| <= 8 deg) with gamma = 0.9.
ClosedLoop RunClosedLoop(double k_e, double k_d, double cart_friction = 0.1) {
  CartPoleParameters parameters;
  parameters.cart_friction = cart_friction;
  const CartPole plant(parameters);
  const FuzzyPdPolicy policy(FuzzyPdParameters{});
  const IntervalReward reward(StateBox{{{CartPole::kPhi, -Radians(8.0), Radians(8.0)}}});
  const EpisodeModel model{&plant, &policy, &reward, 1000, 0.9, 1.0};
  const double theta[2] = {k_e, k_d};
  const double initial[4] = {Radians(5.0), 0.0, 0.0, 0.0};
  Rng rng(56);
  SimulateOptions options;
  options.noise_free = true;
  options.initial_state = initial;
  ClosedLoop result;
  result.trajectory = SimulateEpisode(model, theta, rng, options);
  const int steps = result.trajectory.steps();
  for (int t = 0; t < steps; ++t) {
    const double phi = std::abs(result.trajectory.states[4 * t + CartPole::kPhi]);
    result.largest_phi = std::max(result.largest_phi, phi);
    if (t >= steps - 100) result.final_phi = std::max(result.final_phi, phi);
  }
  return result;
}

// The largest real part of the eigenvalues of the cart-pole linearised about upright under
// a = K_p phi + K_d phi_dot (the fuzzy output's slope at the origin: K_p = C k_e / E,
// K_d = C k_d / D), in the states (phi, phi_dot, p_dot) (p does not enter), from SPEC.md 3.1
// with F = a - b p_dot and D0 = 4 (M + m) - 3 m.
double SlowestClosedLoopRate(double k_e, double k_d, double b) {
  const CartPoleParameters p;
  const double M = p.cart_mass, m = p.pole_mass, l = p.pole_length, g = p.gravity;
  const double d0 = 4.0 * (M + m) - 3.0 * m;
  const double kp = kC * k_e / kE, kd = kC * k_d / kD;
  Eigen::Matrix3d A;
  A << 0.0, 1.0, 0.0,
       (6.0 * (M + m) * g - 6.0 * kp) / (l * d0), -6.0 * kd / (l * d0), 6.0 * b / (l * d0),
       (-3.0 * m * g + 4.0 * kp) / d0, 4.0 * kd / d0, -4.0 * b / d0;
  return Eigen::EigenSolver<Eigen::Matrix3d>(A).eigenvalues().real().maxCoeff();
}

QString Report(double k_e, double k_d, const ClosedLoop& run) {
  return QString::asprintf("k_e %g k_d %g: max |phi| %.4g deg, last second %.3g deg", k_e, k_d,
                           run.largest_phi * 180.0 / kPi, run.final_phi * 180.0 / kPi);
}

}  // namespace

void FuzzyPdPolicyTest::closedLoopBalancesCartPole() {
  // Near the origin u ~ (C / E) k_e phi + (C / D) k_d phi_dot = 6.37 k_e phi + 12.7 k_d phi_dot;
  // the linearised pole needs (C / E) k_e > (M + m) g = 9.81 N/rad, i.e. k_e > 1.54.
  //
  // A PD on the angle alone cannot hold the cart-pole for ever when the cart has friction: the
  // linearised closed loop in (phi, phi_dot, p_dot) has determinant 6 b g / (l D0) > 0 for any
  // gains, so one real eigenvalue is positive, about b g / (K_p - (M + m) g) (holding a lean phi
  // needs the cart to accelerate at g phi, and pushing against friction b p_dot needs a lean
  // growing with p_dot). With k_e = 3 it is 0.099 /s: from 5 deg the pole settles to ~0.5 deg
  // within 2 s and then drifts up by a factor e^0.8 over the remaining 8 s, the cart running
  // away at ~1.4 m/s (8.5 m in 10 s). Without friction that eigenvalue is 0 and phi -> 0.
  const double k_e = 3.0, k_d = 0.5;
  const ClosedLoop run = RunClosedLoop(k_e, k_d);
  const QString what = Report(k_e, k_d, run);
  QVERIFY2(run.trajectory.steps() == 1000 && run.trajectory.failed_at == 0, qPrintable(what));
  // No overshoot beyond the start, never outside the 8 deg interval (R = 0), under 1 deg at the
  // end (0.80 deg measured).
  QVERIFY2(run.largest_phi <= Radians(5.0), qPrintable(what));
  QVERIFY2(run.trajectory.discounted_return == 0.0, qPrintable(what));
  QVERIFY2(run.final_phi <= Radians(1.0), qPrintable(what));
  // The late drift grows at the linearised slow rate: the other modes (-1.6 and -24 /s) have
  // decayed by e^-14 after 9 s, so ln(phi(10 s) / phi(9 s)) is that eigenvalue up to the
  // nonlinear terms at ~1 deg (0.4% measured); 2% allows for them.
  const std::vector<double>& s = run.trajectory.states;
  const double measured_rate = std::log(s[4 * 999] / s[4 * 899]) / 1.0;
  const double predicted_rate = SlowestClosedLoopRate(k_e, k_d, 0.1);
  QVERIFY2(std::abs(measured_rate - predicted_rate) <= 0.02 * predicted_rate,
           qPrintable(QString::asprintf("growth rate %.5g /s, linearised %.5g /s",
                                        measured_rate, predicted_rate)));

  // Frictionless cart: the slow eigenvalue is 0 (the cart coasts) and the angle converges;
  // the slowest angle mode is -1.55 /s, e^-14 after 9 s: far below 1e-3 deg.
  for (const auto& [ke, kd] : {std::pair{3.0, 0.5}, std::pair{2.5, 0.5}, std::pair{5.0, 1.0}}) {
    const ClosedLoop frictionless = RunClosedLoop(ke, kd, 0.0);
    const QString report = Report(ke, kd, frictionless);
    QVERIFY2(frictionless.largest_phi <= Radians(5.0), qPrintable(report));
    QVERIFY2(frictionless.final_phi <= Radians(1e-3), qPrintable(report));
    QVERIFY2(std::abs(SlowestClosedLoopRate(ke, kd, 0.0)) <= 1e-9, qPrintable(report));
  }
}

void FuzzyPdPolicyTest::closedLoopBelowCriticalGainFalls() {
  // The other side of the sign and scale check: k_e = 1.2 < 1.54 is too weak to hold the pole
  // (the linearisation's unstable eigenvalue is 0.59 /s, the pole's own instability, against
  // 0.099 /s at k_e = 3), and gains of the wrong sign push it over.
  QVERIFY(SlowestClosedLoopRate(1.2, 0.5, 0.1) > 0.5);
  for (const auto& [k_e, k_d] : {std::pair{1.2, 0.5}, std::pair{-3.0, -0.5}}) {
    const ClosedLoop run = RunClosedLoop(k_e, k_d);
    QVERIFY2(run.largest_phi > Radians(30.0), qPrintable(Report(k_e, k_d, run)));
    QVERIFY2(run.trajectory.discounted_return < 0.0, qPrintable(Report(k_e, k_d, run)));
  }
}

void FuzzyPdPolicyTest::parameterUnits() {
  // k_e scales the error into E (rad), k_d the rate into D (rad/s): on the cart-pole's phi and
  // phi_dot both are pure numbers.
  const CartPole plant;
  const FuzzyPdPolicy policy{FuzzyPdParameters{}};
  QCOMPARE(policy.parameter_units(plant.state_units(), {"N"}),
           (std::vector<std::string>{"", ""}));
  // On the cart's position (p, p_dot: indices 2 and 3) they carry rad per metre.
  FuzzyPdParameters on_position;
  on_position.error_index = 2;
  on_position.rate_index = 3;
  QCOMPARE(FuzzyPdPolicy{on_position}.parameter_units(plant.state_units(), {"N"}),
           (std::vector<std::string>{"rad/m", "rad/m"}));
  // No units given: the universes' own (a unitless error scaled into radians).
  QCOMPARE(policy.parameter_units({}, {}), (std::vector<std::string>{"rad", "rad/s"}));
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::FuzzyPdPolicyTest)
#include "fuzzy_pd_policy_test.moc"
