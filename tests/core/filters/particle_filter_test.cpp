// The bootstrap particle filter (thesis Alg. 7, SPEC.md 6 item 5) against the closed-form J of the
// linear-Gaussian plant (SPEC.md 3.4): J_hat is unbiased for J, so the mean of J_hat (not of
// log J_hat, which Jensen biases low) over independent repeats must match J within Monte Carlo
// error, for every resampling scheme, N = 1 and N = 100, and ESS-triggered resampling.

#include <QTest>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "filters/particle_filter.h"
#include "rewards/interval_reward.h"
#include "rewards/quadratic_reward.h"
#include "support/linear_gaussian_exact.h"
#include "support/statistics.h"
#include "support/test_plants.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;
using testing::LinearGaussianRollout;
using testing::Moments;

// ds = 2, da = 1: a damped double integrator under a stabilising gain, 15 steps. kappa = 0.3
// makes the N = 1 estimator's relative variance J(2 kappa) / J(kappa)^2 - 1 = 1.17 (from the
// closed form): large enough that a biased filter shows, small enough that the sample mean of
// a bounded (J_hat <= 1, rewards <= 0) estimator is close to normal with thousands of repeats.
LinearGaussianProblem FilterProblem() { return testing::DampedDoubleIntegrator(15, 0.3); }

std::vector<double> RepeatEstimates(const EpisodeModel& model, const ParticleFilterOptions& options,
                                    const Eigen::VectorXd& theta, int repeats, std::uint64_t seed,
                                    double* mean_resamples = nullptr) {
  ParticleFilter filter(model, options);
  Rng rng(seed);
  std::vector<double> estimates(repeats);
  double resamples = 0.0;
  for (int r = 0; r < repeats; ++r) {
    estimates[r] = filter.EstimateLogJ(theta.data(), rng);
    resamples += filter.last_resample_count();
  }
  if (mean_resamples != nullptr) *mean_resamples = resamples / repeats;
  return estimates;
}

const Resampling kSchemes[] = {Resampling::kMultinomial, Resampling::kSystematic,
                               Resampling::kStratified, Resampling::kResidual};

}  // namespace

class ParticleFilterTest : public QObject {
  Q_OBJECT

 private slots:
  void meanOfJHatIsClosedFormJ_data();
  void meanOfJHatIsClosedFormJ();
  void oneParticleIsOneRollout();
  void resamplingEveryStepCountsHorizonMinusOne();
  void hugeNegativeRewardGivesFiniteLogJ();
  void failureBookkeepingOnDeterministicPlant_data();
  void failureBookkeepingOnDeterministicPlant();
  void varianceOfLogJDecreasesWithParticles();
  void optionsValidation();
  void logMeanExpIsStable();
};

void ParticleFilterTest::meanOfJHatIsClosedFormJ_data() {
  QTest::addColumn<int>("particles");
  QTest::addColumn<int>("scheme");
  QTest::addColumn<double>("ess_threshold");
  QTest::addColumn<int>("repeats");
  // N = 1: relative variance 1.17, so 100,000 repeats give a relative SE of 0.34% (4 SE = 1.4%,
  // enough to see the 1.5% change of dropping the last step's reward). N = 100: the relative
  // variance is 0.01-0.03 (measured), 4,000 repeats give a relative SE of 0.2-0.3%.
  for (Resampling scheme : kSchemes) {
    const std::string name = ResamplingName(scheme);
    QTest::newRow(("N=1 " + name).c_str()) << 1 << static_cast<int>(scheme) << 1.0 << 100000;
    QTest::newRow(("N=100 " + name).c_str()) << 100 << static_cast<int>(scheme) << 1.0 << 4000;
    QTest::newRow(("N=100 ESS<0.5N " + name).c_str())
        << 100 << static_cast<int>(scheme) << 0.5 << 4000;
  }
  QTest::newRow("N=10 multinomial") << 10 << static_cast<int>(Resampling::kMultinomial) << 1.0
                                    << 20000;
  // A threshold near 1: resampling at most steps, but not all, through the ratio increment.
  QTest::newRow("N=100 ESS<0.9N systematic") << 100 << static_cast<int>(Resampling::kSystematic)
                                             << 0.9 << 4000;
}

void ParticleFilterTest::meanOfJHatIsClosedFormJ() {
  QFETCH(int, particles);
  QFETCH(int, scheme);
  QFETCH(double, ess_threshold);
  QFETCH(int, repeats);
  const LinearGaussianProblem problem = FilterProblem();
  const LinearGaussianRollout rollout(problem);
  const double log_j = testing::ExactLogJ(problem);

  ParticleFilterOptions options;
  options.particles = particles;
  options.resampling = static_cast<Resampling>(scheme);
  options.ess_threshold = ess_threshold;
  double mean_resamples = 0.0;
  // A different fixed seed per row, so the rows are independent checks.
  const std::uint64_t seed = 1000 + 97 * static_cast<std::uint64_t>(particles) + 13 * scheme +
                             static_cast<std::uint64_t>(100 * ess_threshold);
  const std::vector<double> log_estimates =
      RepeatEstimates(rollout.model(), options, problem.theta(), repeats, seed, &mean_resamples);

  // J_hat / J = exp(log J_hat - log J): the scaling avoids underflow and makes the target 1.
  std::vector<double> ratios(repeats);
  for (int r = 0; r < repeats; ++r) {
    QVERIFY2(std::isfinite(log_estimates[r]), "log J_hat is not finite");
    ratios[r] = std::exp(log_estimates[r] - log_j);
  }
  const testing::SampleMoments moments = Moments(ratios);
  qInfo("log J = %.6f; mean J_hat / J = %.5f, SE %.5f, relative variance %.4f, resamplings %.2f",
        log_j, moments.mean, moments.standard_error, moments.variance, mean_resamples);
  // Unbiasedness: the sample mean of R iid estimates is within 4 standard errors (SE = sample
  // sd / sqrt(R)) of the truth; a false alarm has probability about 6e-5 per row.
  QVERIFY2(std::abs(moments.mean - 1.0) < 4.0 * moments.standard_error,
           qPrintable(QString::asprintf("mean J_hat / J = %.5f, 4 SE = %.5f", moments.mean,
                                        4.0 * moments.standard_error)));
  if (particles > 1 && ess_threshold < 1.0) {
    // The ESS rule must actually be exercised: some steps resample, some do not.
    QVERIFY2(mean_resamples > 0.5 && mean_resamples < problem.horizon - 1.5,
             qPrintable(QString::asprintf("mean resamplings %.2f", mean_resamples)));
  }
}

void ParticleFilterTest::oneParticleIsOneRollout() {
  // SPEC.md 6 item 9 and the header: with N = 1 log J_hat = kappa R of a single rollout. The
  // filter draws the same numbers as RunEpisode, so with equal seeds the two agree exactly.
  const LinearGaussianProblem problem = FilterProblem();
  const LinearGaussianRollout rollout(problem);
  const EpisodeModel model = rollout.model();
  const Eigen::VectorXd theta = problem.theta();
  for (Resampling scheme : kSchemes) {
    ParticleFilterOptions options;
    options.particles = 1;
    options.resampling = scheme;
    ParticleFilter filter(model, options);
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      Rng filter_rng(seed);
      Rng episode_rng(seed);
      const double log_j_hat = filter.EstimateLogJ(theta.data(), filter_rng);
      const double kappa_r =
          model.kappa * RunEpisode(model, theta.data(), episode_rng).discounted_return;
      QCOMPARE(log_j_hat, kappa_r);
    }
  }
}

void ParticleFilterTest::resamplingEveryStepCountsHorizonMinusOne() {
  // Alg. 7: with ess_threshold = 1 the filter resamples at every step before t = n.
  const LinearGaussianProblem problem = FilterProblem();
  const LinearGaussianRollout rollout(problem);
  for (Resampling scheme : kSchemes) {
    ParticleFilterOptions options;
    options.particles = 50;
    options.resampling = scheme;
    ParticleFilter filter(rollout.model(), options);
    Rng rng(5);
    filter.EstimateLogJ(problem.theta().data(), rng);
    QCOMPARE(filter.last_resample_count(), problem.horizon - 1);
  }
}

void ParticleFilterTest::hugeNegativeRewardGivesFiniteLogJ() {
  // SPEC.md 2: a reward of -1e8 must give a finite log weight. kappa = 1 so exp(-1e8)
  // underflows to 0 in the linear domain; only log-sum-exp keeps the estimate finite.
  LinearGaussianProblem problem = FilterProblem();
  problem.kappa = 1.0;
  const LinearGaussianRollout rollout(problem);
  const Eigen::VectorXd theta = problem.theta();
  struct Case {
    const char* name;
    double lower, upper;  // box on s_1
  };
  // "some fail": s_1 starts at N(1, 0.3^2), so about a quarter of the particles start outside
  // |s_1| <= 1.2 and fail at t = 1. "all fail": the box excludes every reachable state.
  const Case cases[] = {{"some fail", -1.2, 1.2}, {"all fail", 50.0, 60.0}};
  for (const Case& c : cases) {
    const QuadraticReward bounded(problem.Q, problem.C, StateBox{{{0, c.lower, c.upper}}}, -1e8);
    EpisodeModel model = rollout.model();
    model.reward = &bounded;
    for (int particles : {1, 100}) {
      for (Resampling scheme : kSchemes) {
        for (double threshold : {1.0, 0.5}) {
          ParticleFilterOptions options;
          options.particles = particles;
          options.resampling = scheme;
          options.ess_threshold = threshold;
          ParticleFilter filter(model, options);
          Rng rng(11);
          for (int r = 0; r < 20; ++r) {
            const double log_j_hat = filter.EstimateLogJ(theta.data(), rng);
            QVERIFY2(std::isfinite(log_j_hat),
                     qPrintable(QString::asprintf("%s, N = %d, %s: log J_hat = %g", c.name,
                                                  particles, ResamplingName(scheme).c_str(),
                                                  log_j_hat)));
            if (c.lower > 0.0) {
              // Every particle fails at t = 1 and the episode stops: log J_hat = kappa * -1e8
              // exactly (log mean of N equal weights, rounding only).
              QVERIFY(std::abs(log_j_hat - (-1e8)) <= 1e-8 * 1e8);
            } else if (particles == 100) {
              // With 100 particles some survive (all failing has probability ~0.25^100), so the
              // estimate is an ordinary number, far above the failure reward.
              QVERIFY2(log_j_hat > -1e3, qPrintable(QString::number(log_j_hat)));
            }
          }
        }
      }
    }
  }
}

void ParticleFilterTest::failureBookkeepingOnDeterministicPlant_data() {
  QTest::addColumn<bool>("terminating");
  QTest::addColumn<int>("particles");
  QTest::addColumn<double>("ess_threshold");
  QTest::newRow("terminating N=1") << true << 1 << 1.0;
  QTest::newRow("terminating N=64") << true << 64 << 1.0;
  QTest::newRow("terminating N=64 ESS") << true << 64 << 0.5;
  QTest::newRow("non-terminating N=1") << false << 1 << 1.0;
  QTest::newRow("non-terminating N=64") << false << 64 << 1.0;
  QTest::newRow("non-terminating N=64 ESS") << false << 64 << 0.5;
}

void ParticleFilterTest::failureBookkeepingOnDeterministicPlant() {
  // A deterministic plant whose state turns NaN at step k (a plant failure, SPEC.md 2), with a
  // reward that ignores the action: every particle has the same return, so log J_hat equals
  // kappa R exactly, and R is known in closed form:
  //   terminating:     R = sum_{t<k} gamma^(t-1) r_t + gamma^(k-1) r_fail,
  //   non-terminating: R = sum_{t<k} gamma^(t-1) r_t + r_fail * DiscountSum(gamma, k, n).
  QFETCH(bool, terminating);
  QFETCH(int, particles);
  QFETCH(double, ess_threshold);
  const int nan_step = 6;
  const int horizon = 12;
  const double gamma = 0.9;
  const double kappa = 0.7;
  const double failure = -1e8;
  const testing::NanAfterPlant plant(2.0, 0.8, 0.0, nan_step);
  const LinearGaussianPolicy policy(2, 1, 0.5);
  const Eigen::Vector2d theta(0.0, 0.0);
  // The quadratic reward always terminates; the interval reward never does. Both earn
  // `failure` on the failed step. The interval reward's region contains every finite x here, so
  // its reward is 0 before the failure.
  const QuadraticReward quadratic(Eigen::Vector2d(1.0, 0.0).asDiagonal(),
                                  Eigen::MatrixXd::Zero(1, 1), StateBox{}, failure);
  const IntervalReward interval(StateBox{{{0, -10.0, 10.0}}}, failure);
  EpisodeModel model;
  model.plant = &plant;
  model.policy = &policy;
  model.reward = terminating ? static_cast<const Reward*>(&quadratic) : &interval;
  model.horizon = horizon;
  model.gamma = gamma;
  model.kappa = kappa;

  double expected = 0.0;
  for (int t = 1; t < nan_step; ++t) {
    const double x = plant.FreeState(t);
    const double r = terminating ? -x * x : 0.0;
    expected += std::pow(gamma, t - 1) * r;
  }
  expected += terminating ? std::pow(gamma, nan_step - 1) * failure
                          : failure * DiscountSum(gamma, nan_step, horizon);
  expected *= kappa;

  ParticleFilterOptions options;
  options.particles = particles;
  options.ess_threshold = ess_threshold;
  ParticleFilter filter(model, options);
  Rng rng(3);
  const double log_j_hat = filter.EstimateLogJ(theta.data(), rng);
  // Identical particles: log mean exp of equal values is that value up to a few ulps of the
  // accumulated sum (relative 1e-12 is generous).
  QVERIFY2(std::abs(log_j_hat - expected) <= 1e-12 * std::abs(expected),
           qPrintable(QString::asprintf("log J_hat %.17g, expected %.17g", log_j_hat, expected)));
}

void ParticleFilterTest::varianceOfLogJDecreasesWithParticles() {
  // For a bootstrap filter Var(log J_hat) shrinks roughly like 1/N. Each sample variance has a
  // standard error sqrt((m4 - v^2) / R) (delta method, no normality assumed); each step down in
  // variance must exceed 4 standard errors of the difference.
  const LinearGaussianProblem problem = FilterProblem();
  const LinearGaussianRollout rollout(problem);
  const int repeats = 1000;
  double previous_variance = 0.0, previous_se = 0.0;
  for (int particles : {1, 10, 100}) {
    ParticleFilterOptions options;
    options.particles = particles;
    const std::vector<double> estimates =
        RepeatEstimates(rollout.model(), options, problem.theta(), repeats, 77 + particles);
    const double variance = Moments(estimates).variance;
    const double se = testing::VarianceStandardError(estimates);
    qInfo("N = %d: Var(log J_hat) = %.5f (SE %.5f)", particles, variance, se);
    if (particles > 1) {
      const double difference = previous_variance - variance;
      QVERIFY2(difference > 4.0 * std::hypot(previous_se, se),
               qPrintable(QString::asprintf("N = %d: variance %.5f vs %.5f", particles, variance,
                                            previous_variance)));
    }
    previous_variance = variance;
    previous_se = se;
  }
}

void ParticleFilterTest::optionsValidation() {
  std::string error;
  ParticleFilterOptions options;
  QVERIFY(options.IsValid(&error));
  options.particles = 0;
  QVERIFY(!options.IsValid(&error));
  QVERIFY2(error.find("particles") != std::string::npos, error.c_str());
  for (double threshold : {0.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    ParticleFilterOptions bad;
    bad.ess_threshold = threshold;
    error.clear();
    QVERIFY(!bad.IsValid(&error));
    QVERIFY2(error.find("ess_threshold") != std::string::npos, error.c_str());
  }
  ParticleFilterOptions edge;
  edge.ess_threshold = 1.0;
  QVERIFY(edge.IsValid(nullptr));
}

void ParticleFilterTest::logMeanExpIsStable() {
  const double inf = std::numeric_limits<double>::infinity();
  QCOMPARE(LogMeanExp({-1e8, -1e8, -1e8}), -1e8);
  QCOMPARE(LogMeanExp({1000.0, 1000.0}), 1000.0);  // exp(1000) overflows; the result must not
  QVERIFY(std::abs(LogMeanExp({0.0, std::log(3.0)}) - std::log(2.0)) < 1e-15);
  QVERIFY(std::abs(LogMeanExp({-inf, 0.0}) - std::log(0.5)) < 1e-15);
  QCOMPARE(LogMeanExp({-inf, -inf}), -inf);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ParticleFilterTest)
#include "particle_filter_test.moc"
