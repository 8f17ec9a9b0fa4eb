// The gradient learners over an EpisodeSource: a simulated source is the model's own fused
// loop (same seed, same batch, same learning history, bit for bit); a device's recorded
// trajectories give the same episodes as that loop when nothing fails (same draws, same
// arithmetic); aborted device episodes are left out of the batch and counted.

#include <QTest>

#include <cmath>
#include <set>
#include <vector>

#include "core/rollout/fake_episode_source.h"
#include "gradients/episode_batch.h"
#include "gradients/policy_gradient.h"
#include "rollout/simulated_episode_source.h"
#include "support/linear_gaussian_exact.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;
using testing::LinearGaussianRollout;
using testing::ScriptedDeviceSource;

// ds = 2, da = 1, 20 steps, noisy; the quadratic reward has no region, so nothing fails.
LinearGaussianProblem Problem() { return testing::DampedDoubleIntegrator(20, 1.0); }

bool SameEpisode(const GradientEpisode& a, const GradientEpisode& b) {
  return a.discounted_rewards == b.discounted_rewards &&
         a.cumulative_grad_log == b.cumulative_grad_log &&
         a.discounted_return == b.discounted_return && a.failed_at == b.failed_at;
}

PolicyGradientOptions LearnerOptions(const Eigen::VectorXd& theta) {
  PolicyGradientOptions options;
  options.iterations = 5;
  options.episodes = 8;
  options.initial_theta = theta;
  return options;
}

}  // namespace

class EpisodeSourceGradientTest : public QObject {
  Q_OBJECT

 private slots:
  void simulatedSourceBatchIsModelBatch();
  void simulatedSourceLearnerSameHistory();
  void deviceTrajectoriesGiveModelBatchWithoutFailures();
  void abortedEpisodesAreLeftOut();
  void allAbortedSkipsTheUpdate();
};

void EpisodeSourceGradientTest::simulatedSourceBatchIsModelBatch() {
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  SimulatedEpisodeSource source(rollout.model());
  const Eigen::VectorXd theta = problem.theta();
  Rng rng_model(4), rng_source(4);
  const std::vector<GradientEpisode> expected =
      CollectEpisodes(rollout.model(), theta.data(), 12, rng_model);
  std::vector<GradientEpisode> batch;
  QCOMPARE(CollectEpisodes(source, theta.data(), 12, rng_source, batch), 0);
  QCOMPARE(batch.size(), expected.size());
  for (std::size_t e = 0; e < batch.size(); ++e) QVERIFY(SameEpisode(batch[e], expected[e]));
}

void EpisodeSourceGradientTest::simulatedSourceLearnerSameHistory() {
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  SimulatedEpisodeSource source(rollout.model());
  PolicyGradient from_model(rollout.model(), LearnerOptions(problem.theta()), 77);
  PolicyGradient from_source(source, LearnerOptions(problem.theta()), 77);
  from_model.Initialize();
  from_source.Initialize();
  while (!from_model.done()) {
    const GradientIterate& a = from_model.Step();
    const GradientIterate& b = from_source.Step();
    QVERIFY(a.theta == b.theta);
    QVERIFY(a.gradient == b.gradient);
    QCOMPARE(a.average_return, b.average_return);
    QCOMPARE(b.aborted_episodes, 0);
  }
  QVERIFY(from_model.theta() == from_source.theta());
}

void EpisodeSourceGradientTest::deviceTrajectoriesGiveModelBatchWithoutFailures() {
  // The device path records each episode (SimulateEpisode underneath) and rebuilds the
  // bookkeeping from the trajectory; with no failure that is the fused loop's result exactly.
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  ScriptedDeviceSource device(rollout.model());
  const Eigen::VectorXd theta = problem.theta();
  Rng rng_model(6), rng_device(6);
  const std::vector<GradientEpisode> expected =
      CollectEpisodes(rollout.model(), theta.data(), 10, rng_model);
  std::vector<GradientEpisode> batch;
  QCOMPARE(CollectEpisodes(device, theta.data(), 10, rng_device, batch), 0);
  QCOMPARE(device.calls(), 10);
  QCOMPARE(batch.size(), expected.size());
  for (std::size_t e = 0; e < batch.size(); ++e) {
    QCOMPARE(batch[e].failed_at, 0);
    QVERIFY(SameEpisode(batch[e], expected[e]));
  }
}

void EpisodeSourceGradientTest::abortedEpisodesAreLeftOut() {
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  ScriptedDeviceSource device(rollout.model(), {1, 3});
  const Eigen::VectorXd theta = problem.theta();
  Rng rng(8);
  std::vector<GradientEpisode> batch;
  QCOMPARE(CollectEpisodes(device, theta.data(), 5, rng, batch), 2);
  QCOMPARE(static_cast<int>(batch.size()), 3);
  for (const GradientEpisode& episode : batch) {
    QCOMPARE(episode.steps(), problem.horizon);
    QVERIFY(std::isfinite(episode.discounted_return));
  }
}

void EpisodeSourceGradientTest::allAbortedSkipsTheUpdate() {
  const LinearGaussianProblem problem = Problem();
  const LinearGaussianRollout rollout(problem);
  // Iteration 1's eight episodes (calls 0-7) all abort; iteration 2 loses one (call 9).
  ScriptedDeviceSource device(rollout.model(), {0, 1, 2, 3, 4, 5, 6, 7, 9});
  PolicyGradient learner(device, LearnerOptions(problem.theta()), 3);
  learner.Initialize();
  const GradientIterate first = learner.Step();
  QVERIFY(first.skipped);
  QCOMPARE(first.aborted_episodes, 8);
  QCOMPARE(first.step_size, 0.0);
  QVERIFY(learner.theta() == problem.theta());  // no update from nothing
  const GradientIterate second = learner.Step();
  QCOMPARE(second.aborted_episodes, 1);
  QVERIFY(!second.skipped);
  QVERIFY(second.gradient.allFinite());
  QVERIFY(learner.theta() != problem.theta());
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::EpisodeSourceGradientTest)
#include "episode_source_gradient_test.moc"
