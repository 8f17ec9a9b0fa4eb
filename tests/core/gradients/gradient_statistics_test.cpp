// The policy-gradient estimators against the analytic gradient of E[R] on the linear-Gaussian
// plant (SPEC.md 3.4, 6 items 1-2; issue 3 point 5). REINFORCE and GPOMDP without a baseline
// are unbiased, so the mean of many independent estimates must match the exact gradient
// within 4 standard errors (SE = sample sd of the estimates / sqrt(repeats); a false alarm
// has probability about 6e-5 per component with these fixed seeds). The optimal baselines
// are estimated from the same batch, which biases the estimate by O(1/episodes); they are
// tested with batches large enough that the bias is a small fraction of one SE. GPOMDP's
// variance is below REINFORCE's on a long horizon.

#include <QTest>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gradients/episode_batch.h"
#include "gradients/gradient_estimators.h"
#include "rewards/quadratic_reward.h"
#include "support/linear_gaussian_exact.h"
#include "support/linear_gaussian_gradient.h"
#include "support/statistics.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;
using testing::LinearGaussianRollout;
using testing::Moments;
using testing::SampleMoments;

// ds = 2, da = 1, n = 10: a stable, lightly coupled plant under the gain theta. At theta = 0
// the exact gradient is (-29.2, -20.3) and one episode's REINFORCE estimate has a sd of about
// 180 per component (measured), so 200,000 episodes resolve it to 4 SE = 5% of its size.
LinearGaussianProblem GradientProblem(double k1, double k2, int horizon = 10) {
  LinearGaussianProblem p;
  p.A.resize(2, 2);
  p.A << 0.9, 0.2, 0.0, 0.8;
  p.B.resize(2, 1);
  p.B << 0.5, 1.0;
  p.W = Eigen::Vector2d(0.01, 0.01).asDiagonal();
  p.m0 = Eigen::Vector2d(1.0, -0.5);
  p.S0 = Eigen::Vector2d(0.1, 0.1).asDiagonal();
  p.K.resize(1, 2);
  p.K << k1, k2;
  p.sigma = 0.5;
  p.Q = Eigen::Vector2d(1.0, 0.5).asDiagonal();
  p.C = Eigen::MatrixXd::Constant(1, 1, 0.1);
  p.horizon = horizon;
  p.gamma = 0.95;
  return p;
}

// `repeats` independent estimates from batches of `episodes`, one row each.
Eigen::MatrixXd RepeatEstimates(const EpisodeModel& model, const Eigen::VectorXd& theta,
                                GradientMethod method, Baseline baseline, int episodes,
                                int repeats, std::uint64_t seed) {
  const int d = static_cast<int>(theta.size());
  Rng rng(seed);
  std::vector<GradientEpisode> batch;
  Eigen::MatrixXd estimates(repeats, d);
  for (int r = 0; r < repeats; ++r) {
    CollectEpisodes(model, theta.data(), episodes, rng, batch);
    estimates.row(r) = EstimateGradient(method, baseline, batch, d).transpose();
  }
  return estimates;
}

SampleMoments ColumnMoments(const Eigen::MatrixXd& estimates, int k) {
  const Eigen::VectorXd column = estimates.col(k);
  return Moments(std::vector<double>(column.data(), column.data() + column.size()));
}

// Mean of each column within 4 SE of `truth`.
void CheckMeanWithinFourSe(const Eigen::MatrixXd& estimates, const Eigen::VectorXd& truth,
                           const char* label) {
  for (int k = 0; k < truth.size(); ++k) {
    const SampleMoments m = ColumnMoments(estimates, k);
    qInfo("%s, component %d: mean %.4f, exact %.4f, SE %.4f (4 SE = %.1f%% of |exact|)", label,
          k + 1, m.mean, truth[k], m.standard_error,
          400.0 * m.standard_error / std::abs(truth[k]));
    QVERIFY2(std::abs(m.mean - truth[k]) < 4.0 * m.standard_error,
             qPrintable(QString::asprintf("%s, component %d: mean %.5f, exact %.5f, 4 SE %.5f",
                                          label, k + 1, m.mean, truth[k],
                                          4.0 * m.standard_error)));
  }
}

}  // namespace

class GradientStatisticsTest : public QObject {
  Q_OBJECT

 private slots:
  void analyticGradientMatchesClosedForm();
  void unbiasedWithoutBaseline_data();
  void unbiasedWithoutBaseline();
  void optimalBaselineWithLargeBatches_data();
  void optimalBaselineWithLargeBatches();
  void optimalBaselinesStayUnbiasedWithFailures_data();
  void optimalBaselinesStayUnbiasedWithFailures();
  void gpomdpVarianceBelowReinforceOnLongHorizon_data();
  void gpomdpVarianceBelowReinforceOnLongHorizon();
};

void GradientStatisticsTest::analyticGradientMatchesClosedForm() {
  // The ground truth checked first: the moment recursion of linear_gaussian_gradient.cpp gives
  // the same E[R] as the trajectory factor of linear_gaussian_exact.cpp (the same sums by
  // another route: 1e-12 relative), and its forward-mode gradient matches central differences
  // of ExactExpectedReturn. With h = 1e-5 the truncation error is h^2 |f'''| / 6 ~ 1e-10 and
  // the rounding error eps |f| / h ~ 1e-10 for |E[R]| ~ 10: 1e-7 relative is ample, and far
  // below the Monte Carlo tolerances of the tests below (a few percent).
  for (const LinearGaussianProblem& problem :
       {GradientProblem(0.0, 0.0), GradientProblem(-0.2, 0.1), GradientProblem(-0.5, -0.3, 50)}) {
    const testing::ExpectedReturnGradient exact = testing::ExpectedReturnAndGradient(problem);
    const double closed = testing::ExactExpectedReturn(problem);
    QVERIFY2(std::abs(exact.value - closed) <= 1e-12 * std::abs(closed),
             qPrintable(QString::asprintf("E[R] %.17g vs %.17g", exact.value, closed)));
    const Eigen::VectorXd theta = problem.theta();
    for (int k = 0; k < theta.size(); ++k) {
      const double h = 1e-5;
      Eigen::VectorXd plus = theta, minus = theta;
      plus[k] += h;
      minus[k] -= h;
      const double central = (testing::ExactExpectedReturn(problem.WithTheta(plus)) -
                              testing::ExactExpectedReturn(problem.WithTheta(minus))) /
                             (2.0 * h);
      QVERIFY2(std::abs(exact.gradient[k] - central) <= 1e-7 * (1.0 + std::abs(central)),
               qPrintable(QString::asprintf("component %d: %.12g vs %.12g", k + 1,
                                            exact.gradient[k], central)));
    }
  }
  // A 2 x 2 action (da = 2, d = 4) through the same check.
  LinearGaussianProblem wide = GradientProblem(0.0, 0.0);
  wide.B.resize(2, 2);
  wide.B << 0.5, 0.1, 1.0, -0.3;
  wide.K.resize(2, 2);
  wide.K << -0.2, 0.1, 0.3, -0.4;
  wide.C = Eigen::Vector2d(0.1, 0.2).asDiagonal();
  const testing::ExpectedReturnGradient exact = testing::ExpectedReturnAndGradient(wide);
  QVERIFY(std::abs(exact.value - testing::ExactExpectedReturn(wide)) <=
          1e-12 * std::abs(exact.value));
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd plus = wide.theta(), minus = wide.theta();
    plus[k] += 1e-5;
    minus[k] -= 1e-5;
    const double central = (testing::ExactExpectedReturn(wide.WithTheta(plus)) -
                            testing::ExactExpectedReturn(wide.WithTheta(minus))) / 2e-5;
    QVERIFY(std::abs(exact.gradient[k] - central) <= 1e-7 * (1.0 + std::abs(central)));
  }
}

void GradientStatisticsTest::unbiasedWithoutBaseline_data() {
  QTest::addColumn<int>("method");
  QTest::addColumn<double>("k1");
  QTest::addColumn<double>("k2");
  // 20,000 batches of 10 episodes: 200,000 episodes per row, about 0.5 s.
  for (GradientMethod method : {GradientMethod::kReinforce, GradientMethod::kGpomdp}) {
    const std::string name = GradientMethodName(method);
    QTest::newRow((name + " theta=0").c_str()) << static_cast<int>(method) << 0.0 << 0.0;
    QTest::newRow((name + " theta=(-0.2,0.1)").c_str())
        << static_cast<int>(method) << -0.2 << 0.1;
  }
}

void GradientStatisticsTest::unbiasedWithoutBaseline() {
  QFETCH(int, method);
  QFETCH(double, k1);
  QFETCH(double, k2);
  const LinearGaussianProblem problem = GradientProblem(k1, k2);
  const LinearGaussianRollout rollout(problem);
  const Eigen::VectorXd truth = testing::ExpectedReturnAndGradient(problem).gradient;
  const std::uint64_t seed = 100 + 10 * static_cast<std::uint64_t>(method) + (k1 != 0.0 ? 1 : 0);
  const Eigen::MatrixXd estimates =
      RepeatEstimates(rollout.model(), problem.theta(), static_cast<GradientMethod>(method),
                      Baseline::kNone, 10, 20000, seed);
  CheckMeanWithinFourSe(estimates, truth, QTest::currentDataTag());
}

void GradientStatisticsTest::optimalBaselineWithLargeBatches_data() {
  QTest::addColumn<int>("method");
  QTest::newRow("reinforce") << static_cast<int>(GradientMethod::kReinforce);
  QTest::newRow("gpomdp") << static_cast<int>(GradientMethod::kGpomdp);
}

void GradientStatisticsTest::optimalBaselineWithLargeBatches() {
  // At theta = 0 the optimal-baseline estimates with 10 episodes per batch are about 40% too
  // small (measured for both methods: means -17.2 and -17.6 against -29.2): the O(1/N) bias of
  // a baseline estimated from the same batch. With 5000 episodes per batch it is 40% / 500 =
  // 0.08% of the gradient, 0.02 in component 1, while 100 repeats give an SE of about 0.09
  // (one episode's sd is about 65 with the baseline): the bias is a quarter of one SE and a
  // 4 SE test of the mean is still a test of the estimator, not of its known bias.
  QFETCH(int, method);
  const LinearGaussianProblem problem = GradientProblem(0.0, 0.0);
  const LinearGaussianRollout rollout(problem);
  const Eigen::VectorXd truth = testing::ExpectedReturnAndGradient(problem).gradient;
  const Eigen::MatrixXd estimates =
      RepeatEstimates(rollout.model(), problem.theta(), static_cast<GradientMethod>(method),
                      Baseline::kOptimal, 5000, 100, 200 + static_cast<std::uint64_t>(method));
  CheckMeanWithinFourSe(estimates, truth, QTest::currentDataTag());
}

void GradientStatisticsTest::optimalBaselinesStayUnbiasedWithFailures_data() {
  QTest::addColumn<int>("method");
  QTest::newRow("reinforce") << static_cast<int>(GradientMethod::kReinforce);
  QTest::newRow("gpomdp") << static_cast<int>(GradientMethod::kGpomdp);
}

void GradientStatisticsTest::optimalBaselinesStayUnbiasedWithFailures() {
  // Episodes of different lengths: ds = da = 1, a box |s| <= 1.5 whose exit ends the episode
  // with a reward of -20 (about 54% of the episodes fail, at various steps). No closed form
  // here, but without a baseline both estimators are unbiased for any return, failures
  // included (the score-function identity), so the optimal-baseline estimate of the same
  // batch must agree with it: the paired difference has mean O(1/N), and its SE is the sample
  // sd of the differences / sqrt(repeats). At 10 episodes per batch the baselines move the
  // mean by +4.0 (REINFORCE) and +5.0 (GPOMDP) of -23.8 (measured); at 5000 that is 0.01,
  // about a sixth of the SE of 100 repeats. This is where GPOMDP's convention for the steps
  // after an episode's end matters: dropping ended episodes from the per-step baseline sums
  // (instead of keeping their frozen score with reward 0) gives -37 here, 200 SE away.
  QFETCH(int, method);
  LinearGaussianProblem problem;
  problem.A = Eigen::MatrixXd::Constant(1, 1, 0.9);
  problem.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  problem.W = Eigen::MatrixXd::Constant(1, 1, 0.01);
  problem.m0 = Eigen::VectorXd::Constant(1, 1.0);
  problem.S0 = Eigen::MatrixXd::Constant(1, 1, 0.1);
  problem.K = Eigen::MatrixXd::Constant(1, 1, 0.0);
  problem.sigma = 0.5;
  problem.Q = Eigen::MatrixXd::Constant(1, 1, 1.0);
  problem.C = Eigen::MatrixXd::Constant(1, 1, 0.1);
  problem.horizon = 10;
  problem.gamma = 0.95;
  const LinearGaussianRollout rollout(problem);
  const QuadraticReward bounded(problem.Q, problem.C, StateBox{{{0, -1.5, 1.5}}}, -20.0);
  EpisodeModel model = rollout.model();
  model.reward = &bounded;
  const GradientMethod gradient_method = static_cast<GradientMethod>(method);
  const int repeats = 100;
  Rng rng(300 + static_cast<std::uint64_t>(method));
  std::vector<GradientEpisode> batch;
  std::vector<double> differences(repeats), plain(repeats);
  int failures = 0, episodes = 0;
  for (int r = 0; r < repeats; ++r) {
    CollectEpisodes(model, problem.theta().data(), 5000, rng, batch);
    const double with = EstimateGradient(gradient_method, Baseline::kOptimal, batch, 1)[0];
    const double without = EstimateGradient(gradient_method, Baseline::kNone, batch, 1)[0];
    differences[r] = with - without;
    plain[r] = without;
    for (const GradientEpisode& episode : batch) failures += episode.failed_at > 0 ? 1 : 0;
    episodes += static_cast<int>(batch.size());
  }
  const SampleMoments d = Moments(differences);
  qInfo("%s: %.1f%% of episodes failed; mean estimate without baseline %.4f; "
        "mean difference %.4f, SE %.4f", QTest::currentDataTag(), 100.0 * failures / episodes,
        Moments(plain).mean, d.mean, d.standard_error);
  // The failures must be common and spread, or this would test nothing new.
  QVERIFY(failures > episodes / 4 && failures < 3 * episodes / 4);
  QVERIFY2(std::abs(d.mean) < 4.0 * d.standard_error,
           qPrintable(QString::asprintf("mean difference %.5f, 4 SE %.5f", d.mean,
                                        4.0 * d.standard_error)));
}

void GradientStatisticsTest::gpomdpVarianceBelowReinforceOnLongHorizon_data() {
  QTest::addColumn<int>("baseline");
  QTest::newRow("no baseline") << static_cast<int>(Baseline::kNone);
  QTest::newRow("optimal baselines") << static_cast<int>(Baseline::kOptimal);
}

void GradientStatisticsTest::gpomdpVarianceBelowReinforceOnLongHorizon() {
  // n = 50 under a stabilising gain: REINFORCE weighs every score by the whole return, GPOMDP
  // only by the rewards that follow it. Independent batches (different seeds) for the two, so
  // the SE of the difference of the sample variances is the hypot of their SEs (delta method,
  // no normality assumed). The difference must exceed 4 of those SEs; the measured ratio
  // Var(GPOMDP) / Var(REINFORCE) is 0.2-0.3, far from 1.
  QFETCH(int, baseline);
  const LinearGaussianProblem problem = GradientProblem(-0.5, -0.3, 50);
  const LinearGaussianRollout rollout(problem);
  const int repeats = 2000, episodes = 10;
  const Eigen::MatrixXd reinforce =
      RepeatEstimates(rollout.model(), problem.theta(), GradientMethod::kReinforce,
                      static_cast<Baseline>(baseline), episodes, repeats, 400 + baseline);
  const Eigen::MatrixXd gpomdp =
      RepeatEstimates(rollout.model(), problem.theta(), GradientMethod::kGpomdp,
                      static_cast<Baseline>(baseline), episodes, repeats, 500 + baseline);
  for (int k = 0; k < 2; ++k) {
    const Eigen::VectorXd r_col = reinforce.col(k), g_col = gpomdp.col(k);
    const std::vector<double> r(r_col.data(), r_col.data() + repeats);
    const std::vector<double> g(g_col.data(), g_col.data() + repeats);
    const double var_r = Moments(r).variance, var_g = Moments(g).variance;
    const double se = std::hypot(testing::VarianceStandardError(r),
                                 testing::VarianceStandardError(g));
    qInfo("%s, component %d: Var REINFORCE %.4g, Var GPOMDP %.4g (ratio %.3f), SE of the "
          "difference %.3g", QTest::currentDataTag(), k + 1, var_r, var_g, var_g / var_r, se);
    QVERIFY2(var_r - var_g > 4.0 * se,
             qPrintable(QString::asprintf("component %d: %.5g vs %.5g, 4 SE %.5g", k + 1, var_r,
                                          var_g, 4.0 * se)));
  }
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::GradientStatisticsTest)
#include "gradient_statistics_test.moc"
