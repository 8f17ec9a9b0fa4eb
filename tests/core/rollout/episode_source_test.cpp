// The simulated episode source against the free functions it wraps: same seed, same numbers,
// bit for bit (the shipped presets' outputs are pinned, so the seam must not move a single
// draw), and the outcome's status from the episode's failure step.

#include <QTest>

#include <stdexcept>
#include <vector>

#include "plants/linear_gaussian.h"
#include "policies/linear_gaussian_policy.h"
#include "rewards/quadratic_reward.h"
#include "rollout/episode.h"
#include "rollout/episode_source.h"
#include "rollout/simulated_episode_source.h"

namespace bps {
namespace {

// A noisy, stable 2-state plant under a noisy linear policy: every draw kind is exercised.
LinearGaussianParameters NoisyParameters() {
  LinearGaussianParameters p;
  p.A.resize(2, 2);
  p.A << 1.0, 0.1, 0.0, 0.9;
  p.B.resize(2, 1);
  p.B << 0.0, 0.1;
  p.W = Eigen::Matrix2d::Identity() * 0.01;
  p.m0 = Eigen::Vector2d(1.0, 0.0);
  p.S0 = Eigen::Matrix2d::Identity() * 0.1;
  return p;
}

// s_{t+1} = 2 s_t with s_1 = 1 and theta = 0: leaves the box |s| <= 10 at t = 5.
LinearGaussianParameters DriftingParameters() {
  LinearGaussianParameters p;
  p.A = Eigen::MatrixXd::Constant(1, 1, 2.0);
  p.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.W = Eigen::MatrixXd::Zero(1, 1);
  p.m0 = Eigen::VectorXd::Constant(1, 1.0);
  p.S0 = Eigen::MatrixXd::Zero(1, 1);
  return p;
}

bool SameTrajectory(const Trajectory& a, const Trajectory& b) {
  return a.states == b.states && a.actions == b.actions && a.rewards == b.rewards &&
         a.discounted_return == b.discounted_return && a.failed_at == b.failed_at &&
         a.state_dim == b.state_dim && a.action_dim == b.action_dim && a.dt == b.dt;
}

}  // namespace

class EpisodeSourceTest : public QObject {
  Q_OBJECT

 private slots:
  void learningEpisodeIsRunEpisodeBitForBit();
  void recordingIsSimulateEpisodeBitForBit();
  void requestMatchesSimulateOptions();
  void outcomeStatusFromFailureStep();
  void abortedOutcomeCarriesReason();
  void incompleteModelIsRefused();
};

void EpisodeSourceTest::learningEpisodeIsRunEpisodeBitForBit() {
  const LinearGaussianPlant plant(NoisyParameters());
  const LinearGaussianPolicy policy(2, 1, 0.5);
  const QuadraticReward reward(Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Constant(1, 1, 0.1));
  const EpisodeModel model{&plant, &policy, &reward, 50, 0.95, 1.0};
  SimulatedEpisodeSource source(model);
  EpisodeSource& as_interface = source;
  QVERIFY(as_interface.simulated_model() != nullptr);
  QCOMPARE(as_interface.gamma(), 0.95);
  QCOMPARE(as_interface.horizon(), 50);
  const double theta[2] = {-0.5, -0.3};
  Rng direct(11), through(11);
  for (int episode = 0; episode < 20; ++episode) {
    const EpisodeReturn expected = RunEpisode(model, theta, direct);
    const EpisodeOutcome outcome = as_interface.Run(theta, through);
    QCOMPARE(outcome.discounted_return, expected.discounted_return);  // exact: same code path
    QCOMPARE(outcome.failed_at, expected.failed_at);
    QVERIFY(outcome.status == EpisodeStatus::kCompleted);
  }
  QVERIFY(direct() == through());  // the generators advanced alike
}

void EpisodeSourceTest::recordingIsSimulateEpisodeBitForBit() {
  const LinearGaussianPlant plant(NoisyParameters());
  const LinearGaussianPolicy policy(2, 1, 0.5);
  const QuadraticReward reward(Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Constant(1, 1, 0.1));
  const EpisodeModel model{&plant, &policy, &reward, 50, 0.95, 1.0};
  SimulatedEpisodeSource source(model);
  const double theta[2] = {-0.5, -0.3};
  Rng direct(12), through(12);
  for (int episode = 0; episode < 5; ++episode) {
    const Trajectory expected = SimulateEpisode(model, theta, direct);
    Trajectory recording;
    const EpisodeOutcome outcome = source.Run(theta, through, &recording);
    QVERIFY(SameTrajectory(recording, expected));
    QCOMPARE(outcome.discounted_return, expected.discounted_return);
  }
}

void EpisodeSourceTest::requestMatchesSimulateOptions() {
  // The test run's request (noise-free, fixed s_1), with and without a recording.
  const LinearGaussianPlant plant(NoisyParameters());
  const LinearGaussianPolicy policy(2, 1, 0.5);
  const QuadraticReward reward(Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Constant(1, 1, 0.1));
  const EpisodeModel model{&plant, &policy, &reward, 40, 0.99, 1.0};
  SimulatedEpisodeSource source(model);
  const double theta[2] = {-0.5, -0.3};
  const double start[2] = {0.7, -0.2};
  SimulateOptions options;
  options.noise_free = true;
  options.initial_state = start;
  EpisodeRequest request;
  request.noise_free = true;
  request.initial_state = start;
  Rng direct(1), through(1), unrecorded(1);
  const Trajectory expected = SimulateEpisode(model, theta, direct, options);
  Trajectory recording;
  const EpisodeOutcome outcome = source.Run(theta, request, through, &recording);
  QVERIFY(SameTrajectory(recording, expected));
  QCOMPARE(recording.states[0], 0.7);
  QCOMPARE(outcome.discounted_return, expected.discounted_return);
  const EpisodeOutcome bare = source.Run(theta, request, unrecorded, nullptr);
  QCOMPARE(bare.discounted_return, expected.discounted_return);
}

void EpisodeSourceTest::outcomeStatusFromFailureStep() {
  const LinearGaussianPlant plant(DriftingParameters());
  const LinearGaussianPolicy policy(1, 1, 0.0);
  const QuadraticReward bounded(Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1),
                                StateBox{{{0, -10.0, 10.0}}}, -1e8);
  const double theta = 0.0;
  {
    SimulatedEpisodeSource source(EpisodeModel{&plant, &policy, &bounded, 20, 0.9, 1.0});
    Rng rng(3), rng2(3);
    const EpisodeOutcome outcome = source.Run(&theta, rng);
    QVERIFY(outcome.status == EpisodeStatus::kFailed);
    QCOMPARE(outcome.failed_at, 5);
    QVERIFY(!outcome.aborted());
    Trajectory recording;
    const EpisodeOutcome recorded = source.Run(&theta, rng2, &recording);
    QCOMPARE(recorded.failed_at, 5);
    QCOMPARE(recording.steps(), 5);
  }
  {
    // Four steps stay inside the box: completed.
    SimulatedEpisodeSource source(EpisodeModel{&plant, &policy, &bounded, 4, 0.9, 1.0});
    Rng rng(3);
    const EpisodeOutcome outcome = source.Run(&theta, rng);
    QVERIFY(outcome.status == EpisodeStatus::kCompleted);
    QCOMPARE(outcome.failed_at, 0);
  }
}

void EpisodeSourceTest::abortedOutcomeCarriesReason() {
  const EpisodeOutcome outcome = EpisodeOutcome::Aborted(AbortReason::kLinkLost);
  QVERIFY(outcome.aborted());
  QVERIFY(outcome.abort_reason == AbortReason::kLinkLost);
  QCOMPARE(outcome.failed_at, 0);
  const EpisodeOutcome completed = EpisodeOutcome::FromReturn(-3.5, 0);
  QVERIFY(!completed.aborted());
  QVERIFY(completed.abort_reason == AbortReason::kNone);
}

void EpisodeSourceTest::incompleteModelIsRefused() {
  const LinearGaussianPolicy policy(1, 1, 0.0);
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                           SimulatedEpisodeSource(EpisodeModel{nullptr, &policy, nullptr}));
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::EpisodeSourceTest)
#include "episode_source_test.moc"
