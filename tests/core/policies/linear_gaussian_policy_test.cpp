// The linear Gaussian policy a ~ N(K s, sigma^2 I) of SPEC.md 2 (core/policies/
// linear_gaussian_policy.h): the row-major layout of theta, the batch and sampling fast paths
// against the base class, the sampled moments, grad log h against central differences, and
// the parameter names.

#include <QTest>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "policies/linear_gaussian_policy.h"
#include "rollout/random.h"
#include "support/statistics.h"

namespace bps {
namespace {

// log N(a; K s, sigma^2 I), K = theta row-major (da x ds).
double LogDensity(const std::vector<double>& theta, const std::vector<double>& s,
                  const std::vector<double>& a, double sigma) {
  const int ds = static_cast<int>(s.size()), da = static_cast<int>(a.size());
  double log_density = 0.0;
  for (int j = 0; j < da; ++j) {
    double mean = 0.0;
    for (int k = 0; k < ds; ++k) mean += theta[j * ds + k] * s[k];
    const double z = (a[j] - mean) / sigma;
    log_density += -0.5 * z * z - std::log(sigma) - 0.5 * std::log(2.0 * std::numbers::pi);
  }
  return log_density;
}

}  // namespace

class LinearGaussianPolicyTest : public QObject {
  Q_OBJECT

 private slots:
  void meanIsKTimesStateRowMajor();
  void fastPathsMatchDefaultImplementations();
  void sampledActionsHaveMeanKsAndSdSigma();
  void gradLogDensityMatchesCentralDifferences();
  void parameterNames();
  void parameterUnits();
};

void LinearGaussianPolicyTest::meanIsKTimesStateRowMajor() {
  // K = [1 2 3; -1 0 0.5] (da = 2, ds = 3), s = (1, -2, 4):
  // K s = (1 - 4 + 12, -1 + 0 + 2) = (9, 1).
  const LinearGaussianPolicy policy(3, 2, 0.5);
  QCOMPARE(policy.parameter_dim(), 6);
  QCOMPARE(policy.state_dim(), 3);
  QCOMPARE(policy.action_dim(), 2);
  QCOMPARE(policy.noise_sd(), 0.5);
  const double theta[6] = {1.0, 2.0, 3.0, -1.0, 0.0, 0.5};
  const double s[3] = {1.0, -2.0, 4.0};
  double a[2] = {0.0, 0.0};
  policy.Mean(theta, s, a);
  QCOMPARE(a[0], 9.0);
  QCOMPARE(a[1], 1.0);
}

void LinearGaussianPolicyTest::fastPathsMatchDefaultImplementations() {
  // MeanBatch and SampleAction override the base class for speed; they must agree with it
  // (the base class gathers one particle at a time and adds noise_sd() * N(0, 1) per
  // component, drawing in the same order). Sums in the same order: exact equality.
  const LinearGaussianPolicy policy(4, 2, 1.3);
  const Policy& base = policy;
  constexpr int kCount = 29;
  Rng rng(61);
  std::vector<double> theta(8);
  for (double& v : theta) v = -2.0 + 4.0 * Uniform01(rng);
  std::vector<double> batch(4 * kCount);
  for (double& v : batch) v = -1.0 + 2.0 * Uniform01(rng);
  std::vector<double> fast(2 * kCount), slow(2 * kCount);
  policy.MeanBatch(theta.data(), batch.data(), kCount, fast.data());
  base.Policy::MeanBatch(theta.data(), batch.data(), kCount, slow.data());
  for (int i = 0; i < 2 * kCount; ++i) QCOMPARE(fast[i], slow[i]);

  Rng rng_fast(62), rng_slow(62);
  for (int i = 0; i < kCount; ++i) {
    double s[4];
    for (int k = 0; k < 4; ++k) s[k] = batch[k * kCount + i];
    double a_fast[2], a_slow[2], mean[2];
    policy.SampleAction(theta.data(), s, a_fast, rng_fast);
    base.Policy::SampleAction(theta.data(), s, a_slow, rng_slow);
    QCOMPARE(a_fast[0], a_slow[0]);
    QCOMPARE(a_fast[1], a_slow[1]);
    policy.Mean(theta.data(), s, mean);
    policy.SampleAction(theta.data(), s, a_fast, rng_fast, /*noise_free=*/true);
    QCOMPARE(a_fast[0], mean[0]);
    QCOMPARE(a_fast[1], mean[1]);
  }
}

void LinearGaussianPolicyTest::sampledActionsHaveMeanKsAndSdSigma() {
  const LinearGaussianPolicy policy(2, 1, 2.0);
  const double theta[2] = {1.5, -0.5};
  const double s[2] = {0.4, 2.0};  // K s = 0.6 - 1.0 = -0.4
  Rng rng(63);
  std::vector<double> draws(100000);
  for (double& a : draws) policy.SampleAction(theta, s, &a, rng);
  const testing::SampleMoments moments = testing::Moments(draws);
  // 4 standard errors with a fixed seed (STYLE.md): the mean's SE is sd / sqrt(n), the
  // variance's from the fourth moment.
  QVERIFY2(std::abs(moments.mean - (-0.4)) <= 4.0 * moments.standard_error,
           qPrintable(QString::asprintf("mean %.5g, SE %.3g", moments.mean,
                                        moments.standard_error)));
  QVERIFY2(std::abs(moments.variance - 4.0) <= 4.0 * testing::VarianceStandardError(draws),
           qPrintable(QString::asprintf("variance %.5g", moments.variance)));
}

void LinearGaussianPolicyTest::gradLogDensityMatchesCentralDifferences() {
  const int ds = 3, da = 2;
  const double sigma = 0.8;
  const LinearGaussianPolicy policy(ds, da, sigma);
  Rng rng(64);
  const double h = 1e-5;
  for (int n = 0; n < 200; ++n) {
    std::vector<double> theta(ds * da), s(ds), a(da);
    for (double& v : theta) v = -2.0 + 4.0 * Uniform01(rng);
    for (double& v : s) v = -1.5 + 3.0 * Uniform01(rng);
    policy.SampleAction(theta.data(), s.data(), a.data(), rng);
    // Accumulates into grad: start from a non-zero vector and subtract it afterwards.
    std::vector<double> grad(ds * da, 1.0);
    policy.AccumulateGradLogDensity(theta.data(), s.data(), a.data(), grad.data());
    for (int i = 0; i < ds * da; ++i) {
      std::vector<double> plus = theta, minus = theta;
      plus[i] += h;
      minus[i] -= h;
      const double fd =
          (LogDensity(plus, s, a, sigma) - LogDensity(minus, s, a, sigma)) / (2.0 * h);
      // log h is quadratic in theta, so the central difference has no truncation error; its
      // rounding is ~eps |log h| / h ~ 1e-10 for |log h| <~ 10. 1e-7 (1 + |g|) leaves a margin.
      QVERIFY2(std::abs((grad[i] - 1.0) - fd) <= 1e-7 * (1.0 + std::abs(fd)),
               qPrintable(QString::asprintf("component %d: %.12g vs %.12g", i, grad[i] - 1.0,
                                            fd)));
    }
  }
}

void LinearGaussianPolicyTest::parameterNames() {
  const std::vector<std::string> cart{"phi", "phi_dot", "p", "p_dot"};
  QCOMPARE(LinearGaussianPolicy(4, 1, 1.0, cart).parameter_names(),
           (std::vector<std::string>{"k_phi", "k_phi_dot", "k_p", "k_p_dot"}));
  QCOMPARE(LinearGaussianPolicy(2, 2, 1.0, {"x", "v"}).parameter_names(),
           (std::vector<std::string>{"k1_x", "k1_v", "k2_x", "k2_v"}));
  // Without (or with the wrong number of) state names: the base class' theta_i.
  QCOMPARE(LinearGaussianPolicy(2, 1, 1.0).parameter_names(),
           (std::vector<std::string>{"theta_1", "theta_2"}));
  QCOMPARE(LinearGaussianPolicy(3, 1, 1.0, {"x"}).parameter_names(),
           (std::vector<std::string>{"theta_1", "theta_2", "theta_3"}));
}

void LinearGaussianPolicyTest::parameterUnits() {
  // The cart-pole: a force per state, k_phi in N/rad ... k_p_dot in N s/m.
  const LinearGaussianPolicy cart(4, 1, 1.0, {"phi", "phi_dot", "p", "p_dot"});
  QCOMPARE(cart.parameter_units({"rad", "rad/s", "m", "m/s"}, {"N"}),
           (std::vector<std::string>{"N/rad", "N s/rad", "N/m", "N s/m"}));
  // Two actions: K row-major, row j in action j's unit.
  const LinearGaussianPolicy two(2, 2, 1.0, {"x", "v"});
  QCOMPARE(two.parameter_units({"m", "m/s"}, {"N", "N m"}),
           (std::vector<std::string>{"N/m", "N s/m", "N", "N s"}));  // N m / m = N
  // The linear-Gaussian plant says no units: pure numbers; missing units count as none.
  QCOMPARE(LinearGaussianPolicy(2, 1, 1.0).parameter_units({"", ""}, {""}),
           (std::vector<std::string>{"", ""}));
  QCOMPARE(LinearGaussianPolicy(2, 1, 1.0).parameter_units({}, {"N"}),
           (std::vector<std::string>{"N", "N"}));
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::LinearGaussianPolicyTest)
#include "linear_gaussian_policy_test.moc"
