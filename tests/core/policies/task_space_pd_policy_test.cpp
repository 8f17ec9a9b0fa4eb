// The task-space PD policy: its mean is the PD law on the configured error states, its batch
// mean equals the scalar one, grad log h matches central differences of log h, and bad
// parameters are refused.

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <QtTest>

#include "plants/pantograph/pantograph.h"
#include "policies/task_space_pd_policy.h"

namespace bps {

namespace {

// log N(a; m, sigma^2 I) for the two-component action.
double LogDensity(const TaskSpacePdPolicy& policy, const double* theta, const double* s,
                  const double* a) {
  double m[2];
  policy.Mean(theta, s, m);
  const double sigma = policy.noise_sd();
  double log_h = 0.0;
  for (int j = 0; j < 2; ++j) {
    const double z = (a[j] - m[j]) / sigma;
    log_h += -0.5 * z * z - std::log(sigma) - 0.5 * std::log(2.0 * 3.141592653589793);
  }
  return log_h;
}

}  // namespace

class TaskSpacePdPolicyTest : public QObject {
  Q_OBJECT

 private slots:
  void MeanIsThePdLawOnTheErrorStates() {
    // Errors at indices 5, 2, 7, 0 of an 8-state plant: the indices are honoured, the rest of
    // the state is ignored.
    TaskSpacePdParameters p;
    p.state_dim = 8;
    p.error_indices = {5, 2, 7, 0};
    p.sigma = 0.5;
    const TaskSpacePdPolicy policy(p);
    const double s[8] = {-0.4, 99.0, 0.3, 99.0, 99.0, 0.002, 99.0, 0.05};
    const double theta[4] = {400.0, 300.0, 40.0, 30.0};  // kp_x, kp_y, kd_x, kd_y
    double a[2];
    policy.Mean(theta, s, a);
    // a_x = kp_x e_x + kd_x e_x_dot = 400 * 0.002 + 40 * 0.05; a_y = 300 * 0.3 + 30 * -0.4.
    QCOMPARE(a[0], 400.0 * 0.002 + 40.0 * 0.05);
    QCOMPARE(a[1], 300.0 * 0.3 + 30.0 * -0.4);
    const std::array<double, 8> du = policy.ActionSensitivity(s);
    const std::array<double, 8> expected = {0.002, 0.0, 0.05, 0.0, 0.0, 0.3, 0.0, -0.4};
    for (int k = 0; k < 8; ++k) QCOMPARE(du[k], expected[k]);
    QCOMPARE(policy.parameter_names(),
             (std::vector<std::string>{"kp_x", "kp_y", "kd_x", "kd_y"}));
    // Noise-free sampling is the mean; with noise the residual has the stated sd (4 standard
    // errors of a 20,000-draw sd estimate: sd * 4 / sqrt(2 * 20000) = 2% of 0.5).
    Rng rng(3);
    double sampled[2];
    policy.SampleAction(theta, s, sampled, rng, true);
    QCOMPARE(sampled[0], a[0]);
    double squares = 0.0;
    const int draws = 20000;
    for (int i = 0; i < draws; ++i) {
      policy.SampleAction(theta, s, sampled, rng);
      squares += (sampled[0] - a[0]) * (sampled[0] - a[0]);
    }
    QVERIFY(std::abs(std::sqrt(squares / draws) - 0.5) < 0.02 * 0.5);
  }

  void MeanBatchEqualsMean() {
    const TaskSpacePdPolicy policy(TaskSpacePdParameters{});
    const int count = 5;
    std::vector<double> soa(9 * count);
    for (int k = 0; k < 9; ++k) {
      for (int i = 0; i < count; ++i) soa[k * count + i] = std::sin(1.0 + k * 0.7 + i * 1.3);
    }
    const double theta[4] = {120.0, 80.0, 15.0, 9.0};
    std::vector<double> batch(2 * count);
    policy.MeanBatch(theta, soa.data(), count, batch.data());
    for (int i = 0; i < count; ++i) {
      double s[9], a[2];
      for (int k = 0; k < 9; ++k) s[k] = soa[k * count + i];
      policy.Mean(theta, s, a);
      QCOMPARE(batch[i], a[0]);  // same operations, same order: exact
      QCOMPARE(batch[count + i], a[1]);
    }
  }

  void GradLogDensityMatchesCentralDifferences() {
    TaskSpacePdParameters p;
    p.sigma = 0.3;
    const TaskSpacePdPolicy policy(p);
    const double s[9] = {0.004, -0.003, 0.02, 0.05, 2.6, 0.5, 0.1, -0.1, 1.2};
    const double a[2] = {1.7, -2.2};
    double theta[4] = {300.0, 250.0, 30.0, 25.0};
    double grad[4] = {0.0, 0.0, 0.0, 0.0};
    policy.AccumulateGradLogDensity(theta, s, a, grad);
    // log h is quadratic in theta, so central differences are exact up to rounding: with
    // h = 1e-3 and |log h| ~ 100 the rounding error is ~1e-14 * 100 / 1e-3 = 1e-9.
    const double h = 1e-3;
    for (int k = 0; k < 4; ++k) {
      double plus[4], minus[4];
      std::copy(theta, theta + 4, plus);
      std::copy(theta, theta + 4, minus);
      plus[k] += h;
      minus[k] -= h;
      const double numeric =
          (LogDensity(policy, plus, s, a) - LogDensity(policy, minus, s, a)) / (2.0 * h);
      QVERIFY2(std::abs(grad[k] - numeric) < 1e-6 * std::max(1.0, std::abs(numeric)),
               qPrintable(QString("k = %1: %2 vs %3").arg(k).arg(grad[k]).arg(numeric)));
    }
    // It accumulates: a second call doubles it.
    const double first = grad[0];
    policy.AccumulateGradLogDensity(theta, s, a, grad);
    QCOMPARE(grad[0], 2.0 * first);
  }

  void RejectsBadParameters() {
    TaskSpacePdParameters p;
    p.sigma = 0.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TaskSpacePdPolicy{p});
    p = {};
    p.error_indices = {0, 1, 2, 9};  // state_dim 9: index 9 is out of range
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TaskSpacePdPolicy{p});
    p = {};
    p.error_indices = {0, 1, 1, 3};  // e_y and e_x_dot on one state
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TaskSpacePdPolicy{p});
  }

  void ParameterUnitsFollowTheControlLaw() {
    // theta = (kp_x, kp_y, kd_x, kd_y) against the pantograph's own units: under computed
    // torque a is an acceleration (1/s^2 per metre of error, 1/s per m/s), under plain PD a
    // force (N/m, N s/m).
    const TaskSpacePdPolicy policy{TaskSpacePdParameters{}};
    const PantographPlant computed_torque;
    QCOMPARE(policy.parameter_units(computed_torque.state_units(), computed_torque.action_units()),
             (std::vector<std::string>{"1/s^2", "1/s^2", "1/s", "1/s"}));
    PantographParameters plain;
    plain.control_law = PantographControlLaw::kPlainPd;
    const PantographPlant plain_pd(plain);
    QCOMPARE(policy.parameter_units(plain_pd.state_units(), plain_pd.action_units()),
             (std::vector<std::string>{"N/m", "N/m", "N s/m", "N s/m"}));
    // The errors read from other indices: the units of those states. Too few units: the
    // missing ones count as pure numbers, never an out-of-range read.
    TaskSpacePdParameters moved;
    moved.state_dim = 4;
    moved.error_indices = {3, 2, 1, 0};
    QCOMPARE(TaskSpacePdPolicy{moved}.parameter_units({"m/s", "m/s", "m", "m"}, {"N", "N"}),
             (std::vector<std::string>{"N/m", "N/m", "N s/m", "N s/m"}));
    QCOMPARE(policy.parameter_units({}, {}), (std::vector<std::string>(4)));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::TaskSpacePdPolicyTest)
#include "task_space_pd_policy_test.moc"
