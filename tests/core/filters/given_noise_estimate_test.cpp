// The estimator with its random numbers given (the correlated pseudo-marginal sampler's u,
// issue 12): log J_hat(theta, u) for u ~ N(0, I) is still unbiased for the closed-form J of the
// linear-Gaussian plant (SPEC.md 3.4) at N = 1, 10 and 100; it is a function of u (the same u
// gives the same bits); a Crank-Nicolson move of u with rho near 1 moves the estimate little
// (the sorted resampling keeps it continuous); and the plants' given-noise methods equal their
// generator-driven ones and map normals onto their initial-state distributions.

#include <QTest>

#include <algorithm>
#include <cmath>
#include <vector>

#include "filters/particle_filter.h"
#include "plants/ballbot/ballbot.h"
#include "plants/cart_pole.h"
#include "plants/linear_gaussian.h"
#include "plants/pantograph/pantograph.h"
#include "support/linear_gaussian_exact.h"
#include "support/statistics.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;
using testing::LinearGaussianRollout;
using testing::Moments;

// The filter tests' problem (see particle_filter_test.cpp): 15 steps, kappa = 0.3, so the
// N = 1 estimator's relative variance is 1.17.
LinearGaussianProblem Problem() { return testing::DampedDoubleIntegrator(15, 0.3); }

std::vector<double> Normals(int count, Rng& rng) {
  std::vector<double> z(count);
  for (double& value : z) value = StandardNormal(rng);
  return z;
}

// u' = rho u + sqrt(1 - rho^2) eps, as CorrelatedNoiseProposal moves it.
std::vector<double> CrankNicolson(const std::vector<double>& u, double rho, Rng& rng) {
  std::vector<double> moved(u.size());
  const double innovation = std::sqrt(1.0 - rho * rho);
  for (std::size_t i = 0; i < u.size(); ++i) {
    moved[i] = rho * u[i] + innovation * StandardNormal(rng);
  }
  return moved;
}

ParticleFilterOptions WithParticles(int particles) {
  ParticleFilterOptions options;
  options.particles = particles;
  return options;
}

}  // namespace

class GivenNoiseEstimateTest : public QObject {
  Q_OBJECT

 private slots:
  void noiseDimensionFollowsTheLayout();
  void meanOfJHatIsClosedFormJ_data();
  void meanOfJHatIsClosedFormJ();
  void sameNormalsGiveTheSameEstimate();
  void oneParticleFilterIsTheGivenNoiseRollout();
  void correlatedMoveChangesTheEstimateLittle_data();
  void correlatedMoveChangesTheEstimateLittle();
  void linearGaussianStepWithNoiseIsStep();
  void initialStatesFromNormalsHaveTheirDistribution();
  void deterministicPlantTakesNoInitialNormals();
};

void GivenNoiseEstimateTest::noiseDimensionFollowsTheLayout() {
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  // ds = 2 initial normals per particle, then per step da = 1 exploration and ds = 2 process
  // normals per particle, and one resampling normal when N > 1.
  QCOMPARE(ParticleFilter(rollout.model(), WithParticles(1)).noise_dimension(), 2 + 15 * 3);
  QCOMPARE(EpisodeNoiseDimension(rollout.model()), 2 + 15 * 3);
  QCOMPARE(ParticleFilter(rollout.model(), WithParticles(10)).noise_dimension(),
           10 * 2 + 15 * (10 * 3 + 1));
}

void GivenNoiseEstimateTest::meanOfJHatIsClosedFormJ_data() {
  QTest::addColumn<int>("particles");
  QTest::addColumn<int>("repeats");
  // Relative variance of J_hat / J: 1.17 at N = 1 (closed form), about 0.1 at N = 10 and 0.01
  // to 0.03 at N = 100 (measured), so these repeats give relative SEs of 0.34%, 0.3%, 0.3%.
  QTest::newRow("N=1") << 1 << 100000;
  QTest::newRow("N=10") << 10 << 10000;
  QTest::newRow("N=100") << 100 << 3000;
}

void GivenNoiseEstimateTest::meanOfJHatIsClosedFormJ() {
  QFETCH(int, particles);
  QFETCH(int, repeats);
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  const double log_j = testing::ExactLogJ(problem);
  ParticleFilter filter(rollout.model(), WithParticles(particles));
  Rng rng(2024 + particles);
  const Eigen::VectorXd theta = problem.theta();
  std::vector<double> ratios(repeats);
  for (int r = 0; r < repeats; ++r) {
    const std::vector<double> u = Normals(filter.noise_dimension(), rng);
    const double log_j_hat = filter.EstimateLogJ(theta.data(), u.data());
    QVERIFY(std::isfinite(log_j_hat));
    ratios[r] = std::exp(log_j_hat - log_j);
  }
  const testing::SampleMoments moments = Moments(ratios);
  qInfo("N = %d: mean J_hat / J = %.5f, SE %.5f, relative variance %.4f", particles,
        moments.mean, moments.standard_error, moments.variance);
  // Unbiasedness within 4 SE of the mean of iid estimates (false alarm about 6e-5 per row).
  QVERIFY2(std::abs(moments.mean - 1.0) < 4.0 * moments.standard_error,
           qPrintable(QString::asprintf("mean J_hat / J = %.5f, 4 SE = %.5f", moments.mean,
                                        4.0 * moments.standard_error)));
}

void GivenNoiseEstimateTest::sameNormalsGiveTheSameEstimate() {
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  for (int particles : {1, 50}) {
    ParticleFilter filter(rollout.model(), WithParticles(particles));
    Rng rng(7);
    const std::vector<double> u = Normals(filter.noise_dimension(), rng);
    const Eigen::VectorXd theta = problem.theta();
    const double first = filter.EstimateLogJ(theta.data(), u.data());
    // Another estimate in between must not leave state behind.
    const std::vector<double> other = Normals(filter.noise_dimension(), rng);
    const double between = filter.EstimateLogJ(theta.data(), other.data());
    QCOMPARE(filter.EstimateLogJ(theta.data(), u.data()), first);
    QVERIFY(between != first);
  }
}

void GivenNoiseEstimateTest::oneParticleFilterIsTheGivenNoiseRollout() {
  // N = 1 is one rollout: kappa R of RunEpisode with the same normals, bit for bit.
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  ParticleFilter filter(rollout.model(), WithParticles(1));
  Rng rng(11);
  const Eigen::VectorXd theta = problem.theta();
  for (int r = 0; r < 20; ++r) {
    const std::vector<double> u = Normals(filter.noise_dimension(), rng);
    QCOMPARE(filter.EstimateLogJ(theta.data(), u.data()),
             problem.kappa * RunEpisode(rollout.model(), theta.data(), u.data()).discounted_return);
  }
}

void GivenNoiseEstimateTest::correlatedMoveChangesTheEstimateLittle_data() {
  QTest::addColumn<int>("particles");
  QTest::newRow("N=1") << 1;
  QTest::newRow("N=100") << 100;
}

void GivenNoiseEstimateTest::correlatedMoveChangesTheEstimateLittle() {
  // The point of the correlated sampler: at rho = 0.999 the log-ratio log J_hat(u') - log
  // J_hat(u) has a small fraction of the variance it has for independent u, u' (2 Var log
  // J_hat). A smooth function of u would give 2 (1 - rho) = 0.002 of it; resampling makes the
  // estimate only piecewise smooth (measured: 0.0008 at N = 1, 0.066 at N = 100; 0.073 at
  // N = 100 when the particles are resampled in index order instead of sorted, so on this
  // two-dimensional state the sort gains little). The bound 0.1 fails an estimate whose
  // numbers do not follow u (then the fraction is 1).
  QFETCH(int, particles);
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  ParticleFilter filter(rollout.model(), WithParticles(particles));
  Rng rng(31);
  const Eigen::VectorXd theta = problem.theta();
  const int pairs = 400;
  std::vector<double> estimates(pairs), differences(pairs);
  for (int r = 0; r < pairs; ++r) {
    const std::vector<double> u = Normals(filter.noise_dimension(), rng);
    const std::vector<double> moved = CrankNicolson(u, 0.999, rng);
    estimates[r] = filter.EstimateLogJ(theta.data(), u.data());
    differences[r] = filter.EstimateLogJ(theta.data(), moved.data()) - estimates[r];
  }
  const double independent = 2.0 * Moments(estimates).variance;
  const double correlated = Moments(differences).variance;
  qInfo("N = %d: Var log-ratio %.3g at rho 0.999 against %.3g for independent u (%.4f)",
        particles, correlated, independent, correlated / independent);
  // 400 pairs estimate each variance within about 7% (sqrt(2 / 399)); the bound is far away.
  QVERIFY2(correlated < 0.1 * independent,
           qPrintable(QString::asprintf("fraction %.4f", correlated / independent)));
}

void GivenNoiseEstimateTest::linearGaussianStepWithNoiseIsStep() {
  // StepBatchWithNoise with the normals Step would draw equals Step, for 3 particles.
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  const LinearGaussianPlant& plant = rollout.plant();
  const int count = 3;
  const double states[] = {1.0, -0.5, 0.2, 0.3, 0.1, -2.0};  // s1 of 3, then s2 of 3
  const double actions[] = {0.4, -1.0, 2.5};
  Rng rng(5);
  std::vector<double> z(2 * count), expected(2 * count), batch(2 * count);
  for (int i = 0; i < count; ++i) {
    Rng copy = rng;
    for (int k = 0; k < 2; ++k) z[k * count + i] = StandardNormal(copy);
    const double s[] = {states[i], states[count + i]};
    double next[2];
    plant.Step(s, actions + i, next, rng);
    for (int k = 0; k < 2; ++k) expected[k * count + i] = next[k];
  }
  plant.StepBatchWithNoise(states, actions, count, z.data(), batch.data());
  for (int k = 0; k < 2 * count; ++k) QVERIFY(std::abs(batch[k] - expected[k]) < 1e-14);
}

void GivenNoiseEstimateTest::initialStatesFromNormalsHaveTheirDistribution() {
  // Each plant's InitialStateFromNormals over z ~ N(0, I) against its SampleInitialState: the
  // same mean and variance per state component (within 5 SE of the difference of two
  // independent sample means of 20,000 draws each; variances within 5 of their SEs), and the
  // draws stay in the sampled range.
  const CartPole cart_pole;
  const Ballbot ballbot;
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  const Plant* plants[] = {&cart_pole, &ballbot, &rollout.plant()};
  for (const Plant* plant : plants) {
    const int ds = plant->state_dim();
    const int nz = plant->initial_state_normals();
    QVERIFY(nz >= 1);
    const int draws = 20000;
    Rng rng(3);
    std::vector<std::vector<double>> given(ds), sampled(ds);
    std::vector<double> s(ds), z(nz);
    for (int r = 0; r < draws; ++r) {
      for (double& value : z) value = StandardNormal(rng);
      plant->InitialStateFromNormals(z.data(), s.data());
      for (int k = 0; k < ds; ++k) given[k].push_back(s[k]);
      plant->SampleInitialState(s.data(), rng);
      for (int k = 0; k < ds; ++k) sampled[k].push_back(s[k]);
    }
    for (int k = 0; k < ds; ++k) {
      const testing::SampleMoments a = Moments(given[k]);
      const testing::SampleMoments b = Moments(sampled[k]);
      const double mean_se = std::hypot(a.standard_error, b.standard_error);
      QVERIFY2(std::abs(a.mean - b.mean) <= 5.0 * mean_se + 1e-15,
               qPrintable(QString::asprintf("component %d: means %.5g, %.5g", k, a.mean, b.mean)));
      const double variance_se = std::hypot(testing::VarianceStandardError(given[k]),
                                            testing::VarianceStandardError(sampled[k]));
      QVERIFY2(std::abs(a.variance - b.variance) <= 5.0 * variance_se + 1e-15,
               qPrintable(QString::asprintf("component %d: variances %.5g, %.5g", k, a.variance,
                                            b.variance)));
      const auto [low, high] = std::minmax_element(sampled[k].begin(), sampled[k].end());
      const auto [given_low, given_high] = std::minmax_element(given[k].begin(), given[k].end());
      if (plant != &rollout.plant()) {  // bounded boxes; the Gaussian start is unbounded
        const double spread = *high - *low;
        QVERIFY(*given_low >= *low - 0.01 * spread && *given_high <= *high + 0.01 * spread);
      }
    }
  }
}

void GivenNoiseEstimateTest::deterministicPlantTakesNoInitialNormals() {
  // The pantograph starts at home: no normals, the same state as SampleInitialState's.
  const PantographPlant pantograph;
  QCOMPARE(pantograph.initial_state_normals(), 0);
  QCOMPARE(pantograph.process_noise_normals(), 0);
  const int ds = pantograph.state_dim();
  std::vector<double> given(ds), sampled(ds);
  pantograph.InitialStateFromNormals(nullptr, given.data());
  Rng rng(1);
  pantograph.SampleInitialState(sampled.data(), rng);
  QCOMPARE(given, sampled);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::GivenNoiseEstimateTest)
#include "given_noise_estimate_test.moc"
