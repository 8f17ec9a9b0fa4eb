// The particle filter over an EpisodeSource: a simulated source gives the filter's own numbers
// bit for bit (N = 1 and the batched N > 1 loop, with either resampling rule), a device-like
// source is the hardware estimate of Alg. 10/11 (N = 1: log J_hat = kappa R of one run), and
// an aborted device episode comes back as no estimate, never as a number.

#include <QTest>

#include <memory>
#include <stdexcept>

#include "core/rollout/fake_episode_source.h"
#include "filters/particle_filter.h"
#include "rollout/simulated_episode_source.h"
#include "support/linear_gaussian_exact.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;
using testing::LinearGaussianRollout;
using testing::ScriptedDeviceSource;

// ds = 2, da = 1, 15 steps, noisy plant and policy (the filter test's problem).
LinearGaussianProblem Problem() { return testing::DampedDoubleIntegrator(15, 0.3); }

ParticleFilterOptions Options(int particles, double ess_threshold = 1.0) {
  ParticleFilterOptions options;
  options.particles = particles;
  options.ess_threshold = ess_threshold;
  return options;
}

}  // namespace

class ParticleFilterSourceTest : public QObject {
  Q_OBJECT

 private slots:
  void simulatedSourceSameEstimates_data();
  void simulatedSourceSameEstimates();
  void deviceSourceIsKappaTimesOneReturn();
  void deviceSourceNeedsOneParticle();
  void abortedEpisodeIsNoEstimate();
};

void ParticleFilterSourceTest::simulatedSourceSameEstimates_data() {
  QTest::addColumn<int>("particles");
  QTest::addColumn<double>("ess_threshold");
  QTest::newRow("N=1") << 1 << 1.0;
  QTest::newRow("N=100, every step") << 100 << 1.0;
  QTest::newRow("N=100, ESS 0.5") << 100 << 0.5;
}

void ParticleFilterSourceTest::simulatedSourceSameEstimates() {
  QFETCH(int, particles);
  QFETCH(double, ess_threshold);
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  SimulatedEpisodeSource source(rollout.model());
  ParticleFilter direct(rollout.model(), Options(particles, ess_threshold));
  ParticleFilter through(source, problem.kappa, Options(particles, ess_threshold));
  const Eigen::VectorXd theta = problem.theta();
  Rng rng_direct(21), rng_through(21);
  for (int r = 0; r < 20; ++r) {
    const double expected = direct.EstimateLogJ(theta.data(), rng_direct);
    const LogTargetResult result = through.Estimate(theta.data(), rng_through);
    QVERIFY(!result.aborted);
    QCOMPARE(result.log_j_hat, expected);  // exact: the same loop on the same draws
    QCOMPARE(through.last_resample_count(), direct.last_resample_count());
  }
}

void ParticleFilterSourceTest::deviceSourceIsKappaTimesOneReturn() {
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  ScriptedDeviceSource device(rollout.model());
  const double kappa = 0.7;  // the estimator's, not the model's (0.3)
  ParticleFilter filter(device, kappa, Options(1));
  const Eigen::VectorXd theta = problem.theta();
  Rng rng_device(5), rng_model(5);
  for (int r = 0; r < 10; ++r) {
    const double expected =
        kappa * RunEpisode(rollout.model(), theta.data(), rng_model).discounted_return;
    QCOMPARE(filter.EstimateLogJ(theta.data(), rng_device), expected);
  }
  QCOMPARE(device.calls(), 10);
}

void ParticleFilterSourceTest::deviceSourceNeedsOneParticle() {
  const LinearGaussianRollout rollout(Problem());
  ScriptedDeviceSource device(rollout.model());
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ParticleFilter(device, 0.3, Options(2)));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ParticleFilter(device, 0.0, Options(1)));
  SimulatedEpisodeSource simulated(rollout.model());
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ParticleFilter(simulated, -1.0, Options(100)));
  ParticleFilter batched(simulated, 0.3, Options(100));  // a simulator runs N > 1
  Q_UNUSED(batched);
}

void ParticleFilterSourceTest::abortedEpisodeIsNoEstimate() {
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  ScriptedDeviceSource device(rollout.model(), {1, 3});
  auto filter = std::make_shared<ParticleFilter>(device, problem.kappa, Options(1));
  const AbortableLogTarget target = MakePmmhLogTarget(filter);
  const Eigen::VectorXd theta = problem.theta();
  Rng rng(9);
  QVERIFY(!target(theta, rng).aborted);  // call 0
  QVERIFY(target(theta, rng).aborted);   // call 1
  QVERIFY(!target(theta, rng).aborted);  // call 2
  // The plain double interface cannot say "no estimate", so it throws rather than invent one.
  bool thrown = false;
  try {
    filter->EstimateLogJ(theta.data(), rng);  // call 3
  } catch (const EpisodeAbortedError& error) {
    thrown = true;
    QVERIFY(error.reason() == AbortReason::kEmergencyStop);
  }
  QVERIFY(thrown);
  QCOMPARE(device.calls(), 4);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ParticleFilterSourceTest)
#include "particle_filter_source_test.moc"
