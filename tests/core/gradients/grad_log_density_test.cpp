// grad_theta log h of LinearGaussianPolicy (SPEC.md 6 item 1: (a - K s) s^T / sigma^2, row-major
// like theta) against central differences of the log density written out here,
//   log N(a; K s, sigma^2 I) = -|a - K s|^2 / (2 sigma^2) - da log sigma - da/2 log(2 pi),
// and the score identities that tie it to SampleAction: E[score] = 0 and
// E[score_k^2] = -E[d^2 log h / d theta_k^2] = s_k^2 / sigma^2 under a ~ h(. | s).

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "policies/linear_gaussian_policy.h"
#include "rollout/random.h"
#include "support/statistics.h"

namespace bps {
namespace {

double LogDensity(const std::vector<double>& theta, const std::vector<double>& s,
                  const std::vector<double>& a, int ds, int da, double sigma) {
  double squared = 0.0;
  for (int j = 0; j < da; ++j) {
    double mean = 0.0;
    for (int k = 0; k < ds; ++k) mean += theta[j * ds + k] * s[k];
    squared += (a[j] - mean) * (a[j] - mean);
  }
  return -squared / (2.0 * sigma * sigma) - da * std::log(sigma) -
         0.5 * da * std::log(2.0 * std::numbers::pi);
}

std::vector<double> Draw(int count, double scale, Rng& rng) {
  std::vector<double> values(count);
  for (double& v : values) v = scale * StandardNormal(rng);
  return values;
}

}  // namespace

class GradLogDensityTest : public QObject {
  Q_OBJECT

 private slots:
  void matchesCentralDifferences_data();
  void matchesCentralDifferences();
  void scoreHasZeroMeanAndFisherVariance();
};

void GradLogDensityTest::matchesCentralDifferences_data() {
  QTest::addColumn<int>("ds");
  QTest::addColumn<int>("da");
  QTest::addColumn<double>("sigma");
  QTest::newRow("ds=1 da=1") << 1 << 1 << 0.5;
  QTest::newRow("ds=4 da=1 (cart-pole)") << 4 << 1 << 2.0;
  QTest::newRow("ds=2 da=2") << 2 << 2 << 0.3;
  QTest::newRow("ds=3 da=2") << 3 << 2 << 1.0;
  QTest::newRow("ds=10 da=3 (ballbot)") << 10 << 3 << 0.7;
}

void GradLogDensityTest::matchesCentralDifferences() {
  QFETCH(int, ds);
  QFETCH(int, da);
  QFETCH(double, sigma);
  const LinearGaussianPolicy policy(ds, da, sigma);
  QCOMPARE(policy.parameter_dim(), ds * da);
  Rng rng(17 + 10 * ds + da);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> theta = Draw(ds * da, 2.0, rng);
    const std::vector<double> s = Draw(ds, 1.5, rng);
    const std::vector<double> a = Draw(da, 3.0, rng);
    // AccumulateGradLogDensity adds to what is there.
    const std::vector<double> start = Draw(ds * da, 1.0, rng);
    std::vector<double> grad = start;
    policy.AccumulateGradLogDensity(theta.data(), s.data(), a.data(), grad.data());
    for (int i = 0; i < ds * da; ++i) {
      // log h is quadratic in theta, so the central difference has no truncation error; what
      // remains is rounding, about eps |log h| / h = 2e-16 * 100 / 1e-4 = 2e-10.
      const double h = 1e-4;
      std::vector<double> plus = theta, minus = theta;
      plus[i] += h;
      minus[i] -= h;
      const double central = (LogDensity(plus, s, a, ds, da, sigma) -
                              LogDensity(minus, s, a, ds, da, sigma)) / (2.0 * h);
      const double got = grad[i] - start[i];
      QVERIFY2(std::abs(got - central) <= 1e-8 * (1.0 + std::abs(central)),
               qPrintable(QString::asprintf("trial %d, theta_%d: %.12g vs %.12g", trial, i + 1,
                                            got, central)));
    }
  }
}

void GradLogDensityTest::scoreHasZeroMeanAndFisherVariance() {
  // With a ~ SampleAction(theta, s): E[score_k] = 0 and E[score_k^2] = s_k^2 / sigma^2 (for
  // component k = (j, m) of theta the score is (a_j - K_j s) s_m / sigma^2). Both within 4 SE
  // of 100,000 draws (SE = sample sd / sqrt(draws)). This ties the density's sigma to the
  // sampler's: a policy that drew with sigma^2 where it meant sigma would fail the second.
  const int ds = 3, da = 2, draws = 100000;
  const double sigma = 0.6;
  const LinearGaussianPolicy policy(ds, da, sigma);
  const std::vector<double> theta = {0.5, -1.0, 2.0, 0.3, 0.0, -0.7};
  const std::vector<double> s = {1.2, -0.4, 0.9};
  Rng rng(23);
  std::vector<std::vector<double>> scores(ds * da, std::vector<double>(draws));
  std::vector<std::vector<double>> squares(ds * da, std::vector<double>(draws));
  std::vector<double> a(da), grad(ds * da);
  for (int n = 0; n < draws; ++n) {
    policy.SampleAction(theta.data(), s.data(), a.data(), rng);
    std::fill(grad.begin(), grad.end(), 0.0);
    policy.AccumulateGradLogDensity(theta.data(), s.data(), a.data(), grad.data());
    for (int i = 0; i < ds * da; ++i) {
      scores[i][n] = grad[i];
      squares[i][n] = grad[i] * grad[i];
    }
  }
  for (int i = 0; i < ds * da; ++i) {
    const testing::SampleMoments mean = testing::Moments(scores[i]);
    const testing::SampleMoments square = testing::Moments(squares[i]);
    const double fisher = s[i % ds] * s[i % ds] / (sigma * sigma);
    QVERIFY2(std::abs(mean.mean) < 4.0 * mean.standard_error,
             qPrintable(QString::asprintf("theta_%d: mean score %.5f, 4 SE %.5f", i + 1,
                                          mean.mean, 4.0 * mean.standard_error)));
    QVERIFY2(std::abs(square.mean - fisher) < 4.0 * square.standard_error,
             qPrintable(QString::asprintf("theta_%d: E[score^2] %.5f, Fisher %.5f, 4 SE %.5f",
                                          i + 1, square.mean, fisher,
                                          4.0 * square.standard_error)));
  }
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::GradLogDensityTest)
#include "grad_log_density_test.moc"
