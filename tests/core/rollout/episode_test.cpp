// The rollout conventions of SPEC.md 2 (core/rollout/episode.h): t = 1..n, the policy acts on
// s_t, r_t = r(s_t, a_t), R = sum gamma^(t-1) r_t; a failure earns the reward's failure reward
// and either ends the episode (terminating rewards) or freezes the state and charges the failure
// reward for every remaining step (non-terminating rewards).

#include <QTest>

#include <cmath>
#include <limits>
#include <vector>

#include "plants/linear_gaussian.h"
#include "policies/linear_gaussian_policy.h"
#include "rewards/interval_reward.h"
#include "rewards/quadratic_reward.h"
#include "rollout/episode.h"
#include "support/test_plants.h"

namespace bps {
namespace {

using testing::NanAfterPlant;

LinearGaussianParameters DriftingParameters() {
  // s_{t+1} = 2 s_t + a_t with no noise and s_1 = 1: deterministic; s_t = 2^(t-1) for theta = 0.
  LinearGaussianParameters p;
  p.A = Eigen::MatrixXd::Constant(1, 1, 2.0);
  p.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.W = Eigen::MatrixXd::Zero(1, 1);
  p.m0 = Eigen::VectorXd::Constant(1, 1.0);
  p.S0 = Eigen::MatrixXd::Zero(1, 1);
  return p;
}

double DiscountedSum(const std::vector<double>& rewards, double gamma) {
  double total = 0.0, discount = 1.0;
  for (double r : rewards) {
    total += discount * r;
    discount *= gamma;
  }
  return total;
}

}  // namespace

class EpisodeTest : public QObject {
  Q_OBJECT

 private slots:
  void discountSumClosedFormMatchesLoop();
  void returnIsDiscountedSumOfTrajectoryRewards();
  void stepOrderPolicyRewardThenPlant();
  void runEpisodeMatchesSimulateEpisode();
  void terminatingFailureEndsEpisode();
  void failureAtFirstStep();
  void nonTerminatingPlantFailureChargesRemainingSteps();
  void leavingIntervalRegionIsNotAFailure();
  void noiseFreeActsWithTheMean();
};

void EpisodeTest::discountSumClosedFormMatchesLoop() {
  for (double gamma : {0.0, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    for (int first : {1, 2, 7, 500}) {
      for (int last : {first - 1, first, first + 3, 1000}) {
        double loop = 0.0;
        for (int t = first; t <= last; ++t) loop += std::pow(gamma, t - 1);
        const double closed = DiscountSum(gamma, first, last);
        // The geometric-series formula and the loop round differently; 1e-12 relative.
        QVERIFY2(std::abs(closed - loop) <= 1e-12 * std::max(1.0, std::abs(loop)),
                 qPrintable(QString::asprintf("gamma %g [%d, %d]: %.17g vs %.17g", gamma, first,
                                              last, closed, loop)));
      }
    }
  }
  QCOMPARE(DiscountSum(0.9, 5, 4), 0.0);
  QCOMPARE(DiscountSum(1.0, 1, 1000), 1000.0);
}

void EpisodeTest::returnIsDiscountedSumOfTrajectoryRewards() {
  LinearGaussianParameters p;
  p.A.resize(2, 2);
  p.A << 1.0, 0.1, 0.0, 0.9;
  p.B.resize(2, 1);
  p.B << 0.0, 0.1;
  p.W = Eigen::Matrix2d::Identity() * 0.01;
  p.m0 = Eigen::Vector2d(1.0, 0.0);
  p.S0 = Eigen::Matrix2d::Identity() * 0.1;
  const LinearGaussianPlant plant(p);
  const LinearGaussianPolicy policy(2, 1, 0.5);
  const QuadraticReward reward(Eigen::Vector2d(1.0, 0.5).asDiagonal(),
                               Eigen::MatrixXd::Constant(1, 1, 0.1));
  EpisodeModel model{&plant, &policy, &reward, 40, 0.95, 1.0};
  const Eigen::Vector2d theta(-1.0, -0.5);
  Rng rng(1);
  for (int r = 0; r < 20; ++r) {
    const Trajectory trajectory = SimulateEpisode(model, theta.data(), rng);
    QCOMPARE(trajectory.steps(), 40);
    QCOMPARE(static_cast<int>(trajectory.states.size()), 80);
    QCOMPARE(static_cast<int>(trajectory.actions.size()), 40);
    QCOMPARE(trajectory.failed_at, 0);
    // Each recorded reward is r(s_t, a_t) of the recorded pair, and R their discounted sum.
    for (int t = 0; t < 40; ++t) {
      QCOMPARE(trajectory.rewards[t],
               reward.Evaluate(&trajectory.states[2 * t], &trajectory.actions[t]));
    }
    const double expected = DiscountedSum(trajectory.rewards, 0.95);
    QVERIFY(std::abs(trajectory.discounted_return - expected) <= 1e-12 * std::abs(expected));
  }
}

void EpisodeTest::stepOrderPolicyRewardThenPlant() {
  // Deterministic: s_1 = 1, a_t = theta s_t = -0.5 s_t, s_{t+1} = 2 s_t + a_t = 1.5 s_t. So
  // s_t = 1.5^(t-1), a_t = -0.5 s_t, r_t = -(s_t^2 + 0.2 a_t^2); R = sum gamma^(t-1) r_t.
  const LinearGaussianPlant plant(DriftingParameters());
  const LinearGaussianPolicy policy(1, 1, 0.0);
  const QuadraticReward reward(Eigen::MatrixXd::Constant(1, 1, 1.0),
                               Eigen::MatrixXd::Constant(1, 1, 0.2));
  EpisodeModel model{&plant, &policy, &reward, 6, 0.8, 1.0};
  const double theta = -0.5;
  Rng rng(2);
  const Trajectory trajectory = SimulateEpisode(model, &theta, rng);
  double expected = 0.0;
  for (int t = 1; t <= 6; ++t) {
    const double s = std::pow(1.5, t - 1);
    const double a = -0.5 * s;
    QVERIFY(std::abs(trajectory.states[t - 1] - s) < 1e-12 * s);
    QVERIFY(std::abs(trajectory.actions[t - 1] - a) < 1e-12 * s);
    expected += std::pow(0.8, t - 1) * -(s * s + 0.2 * a * a);
  }
  QVERIFY(std::abs(trajectory.discounted_return - expected) < 1e-12 * std::abs(expected));
  Rng rng2(2);
  QVERIFY(std::abs(RunEpisode(model, &theta, rng2).discounted_return - expected) <
          1e-12 * std::abs(expected));
}

void EpisodeTest::runEpisodeMatchesSimulateEpisode() {
  // episode.h: RunEpisode is one episode without its time series. With equal seeds both draw
  // the same numbers, so the particle filter's N = 1 estimate and `bps simulate` see the same
  // episode.
  LinearGaussianParameters p = DriftingParameters();
  p.A(0, 0) = 0.9;
  p.W(0, 0) = 0.05;
  p.S0(0, 0) = 0.3;
  const LinearGaussianPlant plant(p);
  const LinearGaussianPolicy policy(1, 1, 0.4);
  const QuadraticReward bounded(Eigen::MatrixXd::Constant(1, 1, 1.0),
                                Eigen::MatrixXd::Constant(1, 1, 0.1), StateBox{{{0, -1.5, 1.5}}},
                                -100.0);
  EpisodeModel model{&plant, &policy, &bounded, 30, 0.97, 1.0};
  const double theta = -0.3;
  int failures = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng a(seed), b(seed);
    const EpisodeReturn run = RunEpisode(model, &theta, a);
    const Trajectory simulated = SimulateEpisode(model, &theta, b);
    QCOMPARE(run.discounted_return, simulated.discounted_return);
    QCOMPARE(run.failed_at, simulated.failed_at);
    if (run.failed_at > 0) ++failures;
  }
  QVERIFY(failures > 0 && failures < 200);  // both kinds of episode were compared
}

void EpisodeTest::terminatingFailureEndsEpisode() {
  // s_t = 2^(t-1) with theta = 0; the bounded quadratic reward's box |s| <= 10 is left at t = 5
  // (s_5 = 16). Steps 1-4 earn -s_t^2, step 5 earns the failure reward, and the episode stops.
  const LinearGaussianPlant plant(DriftingParameters());
  const LinearGaussianPolicy policy(1, 1, 0.0);
  const double failure = -1e8;
  const QuadraticReward bounded(Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1),
                                StateBox{{{0, -10.0, 10.0}}}, failure);
  const double gamma = 0.9;
  EpisodeModel model{&plant, &policy, &bounded, 20, gamma, 1.0};
  const double theta = 0.0;
  Rng rng(3);
  const Trajectory trajectory = SimulateEpisode(model, &theta, rng);
  QCOMPARE(trajectory.failed_at, 5);
  QCOMPARE(trajectory.steps(), 5);
  QCOMPARE(trajectory.rewards.back(), failure);
  double expected = 0.0;
  for (int t = 1; t <= 4; ++t) expected += std::pow(gamma, t - 1) * -std::pow(4.0, t - 1);
  expected += std::pow(gamma, 4) * failure;
  QVERIFY(std::abs(trajectory.discounted_return - expected) <= 1e-12 * std::abs(expected));
  Rng rng2(3);
  const EpisodeReturn run = RunEpisode(model, &theta, rng2);
  QCOMPARE(run.failed_at, 5);
  QVERIFY(std::abs(run.discounted_return - expected) <= 1e-12 * std::abs(expected));
}

void EpisodeTest::failureAtFirstStep() {
  // s_1 outside the box: R is the undiscounted failure reward alone.
  const LinearGaussianPlant plant(DriftingParameters());
  const LinearGaussianPolicy policy(1, 1, 0.0);
  const QuadraticReward bounded(Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1),
                                StateBox{{{0, 5.0, 10.0}}}, -1e8);
  EpisodeModel model{&plant, &policy, &bounded, 20, 0.9, 1.0};
  const double theta = 0.0;
  Rng rng(4);
  const Trajectory trajectory = SimulateEpisode(model, &theta, rng);
  QCOMPARE(trajectory.failed_at, 1);
  QCOMPARE(trajectory.steps(), 1);
  QCOMPARE(trajectory.discounted_return, -1e8);
  const EpisodeReturn run = RunEpisode(model, &theta, rng);
  QCOMPARE(run.failed_at, 1);
  QCOMPARE(run.discounted_return, -1e8);
}

void EpisodeTest::nonTerminatingPlantFailureChargesRemainingSteps() {
  // The plant's state turns NaN at step k = 7 (a plant failure); the interval reward does not
  // terminate, so steps 7..n each earn its outside reward: R = outside * DiscountSum(gamma, 7, n)
  // (every earlier step is inside the region and earns 0).
  const int nan_step = 7, horizon = 25;
  const double gamma = 0.95, outside = -10.0;
  const NanAfterPlant plant(0.5, 0.9, 0.0, nan_step);
  const LinearGaussianPolicy policy(2, 1, 0.3);
  const IntervalReward interval(StateBox{{{0, -1.0, 1.0}}}, outside);
  EpisodeModel model{&plant, &policy, &interval, horizon, gamma, 1.0};
  const double theta[2] = {0.0, 0.0};
  const double expected = outside * DiscountSum(gamma, nan_step, horizon);
  Rng rng(5);
  const Trajectory trajectory = SimulateEpisode(model, theta, rng);
  QCOMPARE(trajectory.failed_at, nan_step);
  QCOMPARE(trajectory.steps(), horizon);  // recorded to the end with the frozen state
  for (int t = 1; t <= horizon; ++t) {
    QCOMPARE(trajectory.rewards[t - 1], t < nan_step ? 0.0 : outside);
  }
  QVERIFY(std::abs(trajectory.discounted_return - expected) <= 1e-12 * std::abs(expected));
  Rng rng2(5);
  const EpisodeReturn run = RunEpisode(model, theta, rng2);
  QCOMPARE(run.failed_at, nan_step);
  QVERIFY(std::abs(run.discounted_return - expected) <= 1e-12 * std::abs(expected));
}

void EpisodeTest::leavingIntervalRegionIsNotAFailure() {
  // The interval reward's region is a reward, not a failure: x_t = 0.5 * 1.5^(t-1) leaves
  // |x| <= 1 at t = 3 and the episode goes on, earning `outside` on those steps.
  const NanAfterPlant plant(0.5, 1.5, 0.0, 0);
  const LinearGaussianPolicy policy(2, 1, 0.3);
  const IntervalReward interval(StateBox{{{0, -1.0, 1.0}}}, -10.0);
  EpisodeModel model{&plant, &policy, &interval, 10, 1.0, 1.0};
  const double theta[2] = {0.0, 0.0};
  Rng rng(6);
  const Trajectory trajectory = SimulateEpisode(model, theta, rng);
  QCOMPARE(trajectory.failed_at, 0);
  QCOMPARE(trajectory.steps(), 10);
  QCOMPARE(trajectory.rewards[1], 0.0);    // x_2 = 0.75
  QCOMPARE(trajectory.rewards[2], -10.0);  // x_3 = 1.125
  QCOMPARE(trajectory.discounted_return, -80.0);
}

void EpisodeTest::noiseFreeActsWithTheMean() {
  LinearGaussianParameters p = DriftingParameters();
  p.A(0, 0) = 0.9;
  p.W(0, 0) = 0.01;
  p.S0(0, 0) = 0.2;
  const LinearGaussianPlant plant(p);
  const LinearGaussianPolicy policy(1, 1, 5.0);  // large noise that must not appear
  const QuadraticReward reward(Eigen::MatrixXd::Constant(1, 1, 1.0),
                               Eigen::MatrixXd::Constant(1, 1, 1.0));
  EpisodeModel model{&plant, &policy, &reward, 15, 1.0, 1.0};
  const double theta = -0.7;
  const double start = 2.0;
  SimulateOptions options;
  options.noise_free = true;
  options.initial_state = &start;
  Rng rng(7);
  const Trajectory trajectory = SimulateEpisode(model, &theta, rng, options);
  QCOMPARE(trajectory.states[0], start);
  for (int t = 0; t < trajectory.steps(); ++t) {
    QCOMPARE(trajectory.actions[t], theta * trajectory.states[t]);
  }
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::EpisodeTest)
#include "episode_test.moc"
