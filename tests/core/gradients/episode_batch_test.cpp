// CollectEpisodes (core/gradients/episode_batch.h): the policy-gradient batch follows the rollout
// conventions of SPEC.md 2 and core/rollout/episode.cpp exactly (same draws, same returns, same
// failure handling), and its bookkeeping (discounted rewards, cumulative grad log h) is what a
// recorded trajectory says it should be.

#include <QTest>

#include <cmath>
#include <cstdint>
#include <vector>

#include "gradients/episode_batch.h"
#include "policies/linear_gaussian_policy.h"
#include "rewards/interval_reward.h"
#include "rewards/quadratic_reward.h"
#include "rollout/episode.h"
#include "support/linear_gaussian_exact.h"
#include "support/test_plants.h"

namespace bps {
namespace {

using testing::LinearGaussianProblem;
using testing::LinearGaussianRollout;
using testing::NanAfterPlant;

// ds = 2, da = 1, 12 steps; unstable open loop (a = 1.1) under a weak gain, so a box on s_1
// makes a good share of episodes fail at different steps.
LinearGaussianProblem BatchProblem() {
  LinearGaussianProblem p;
  p.A.resize(2, 2);
  p.A << 1.1, 0.2, 0.0, 0.8;
  p.B.resize(2, 1);
  p.B << 0.5, 1.0;
  p.W = Eigen::Vector2d(0.01, 0.01).asDiagonal();
  p.m0 = Eigen::Vector2d(1.0, -0.5);
  p.S0 = Eigen::Vector2d(0.1, 0.1).asDiagonal();
  p.K.resize(1, 2);
  p.K << -0.3, 0.1;
  p.sigma = 0.7;
  p.Q = Eigen::Vector2d(1.0, 0.5).asDiagonal();
  p.C = Eigen::MatrixXd::Constant(1, 1, 0.1);
  p.horizon = 12;
  p.gamma = 0.9;
  return p;
}

// The three reward conventions on the same plant: no failure, terminating failure (a box that
// about half the episodes leave), non-terminating plant failure is tested on NanAfterPlant.
struct RewardCase {
  const char* name;
  const Reward* reward;
};

}  // namespace

class EpisodeBatchTest : public QObject {
  Q_OBJECT

 private slots:
  void returnsAndDrawsMatchRunEpisode();
  void bookkeepingMatchesSimulateEpisode();
  void terminatingPlantFailure();
  void nonTerminatingPlantFailureFreezesTheScore();
  void rewardFailureKeepsTheDrawnActionsScore();
  void reusedBatchEqualsFreshBatch();
  void invalidInputsThrow();
};

void EpisodeBatchTest::returnsAndDrawsMatchRunEpisode() {
  // Same seed, same draws in the same order: every return and failure step equal bit for bit,
  // and the generators end in the same state.
  const LinearGaussianProblem problem = BatchProblem();
  const LinearGaussianRollout rollout(problem);
  const QuadraticReward bounded(problem.Q, problem.C, StateBox{{{0, -1.6, 1.6}}}, -50.0);
  const IntervalReward interval(StateBox{{{0, -1.2, 1.2}}}, -10.0);
  const RewardCase cases[] = {{"quadratic", &rollout.reward()},
                              {"bounded quadratic", &bounded},
                              {"interval", &interval}};
  const Eigen::VectorXd theta = problem.theta();
  for (const RewardCase& c : cases) {
    EpisodeModel model = rollout.model();
    model.reward = c.reward;
    const int episodes = 200;
    Rng batch_rng(42), episode_rng(42);
    const std::vector<GradientEpisode> batch =
        CollectEpisodes(model, theta.data(), episodes, batch_rng);
    QCOMPARE(static_cast<int>(batch.size()), episodes);
    int failures = 0;
    for (const GradientEpisode& episode : batch) {
      const EpisodeReturn expected = RunEpisode(model, theta.data(), episode_rng);
      QCOMPARE(episode.discounted_return, expected.discounted_return);
      QCOMPARE(episode.failed_at, expected.failed_at);
      failures += episode.failed_at > 0 ? 1 : 0;
    }
    QCOMPARE(batch_rng(), episode_rng());
    qInfo("%s: %d of %d episodes failed", c.name, failures, episodes);
    if (c.reward == &bounded) QVERIFY(failures > 20 && failures < episodes - 20);
  }
}

void EpisodeBatchTest::bookkeepingMatchesSimulateEpisode() {
  // SimulateEpisode draws the same numbers as RunEpisode too, and records s_t, a_t and r_t, so
  // from it the bookkeeping is recomputed independently: gamma^(t-1) r_t (the same products,
  // hence exact) and sum_{tau <= t} grad log h(a_tau | s_tau) with grad log h written here as
  // (a - K s) s^T / sigma^2 (SPEC.md 6 item 1).
  const LinearGaussianProblem problem = BatchProblem();
  const LinearGaussianRollout rollout(problem);
  // Failures only by leaving the box (found before the action is drawn): with -1e8 no reward
  // falls below the failure reward, and SimulateEpisode keeps no action of a failed step.
  const QuadraticReward bounded(problem.Q, problem.C, StateBox{{{0, -1.6, 1.6}}}, -1e8);
  const Eigen::VectorXd theta = problem.theta();
  const int d = 2;
  for (const Reward* reward : {static_cast<const Reward*>(&rollout.reward()),
                               static_cast<const Reward*>(&bounded)}) {
    EpisodeModel model = rollout.model();
    model.reward = reward;
    Rng batch_rng(7), simulate_rng(7);
    const std::vector<GradientEpisode> batch = CollectEpisodes(model, theta.data(), 50, batch_rng);
    for (const GradientEpisode& episode : batch) {
      const Trajectory trajectory = SimulateEpisode(model, theta.data(), simulate_rng);
      QCOMPARE(episode.steps(), trajectory.steps());
      QCOMPARE(episode.failed_at, trajectory.failed_at);
      QCOMPARE(episode.cumulative_grad_log.size(), static_cast<std::size_t>(episode.steps() * d));
      Eigen::Vector2d running = Eigen::Vector2d::Zero();
      double discount = 1.0;
      double total = 0.0;
      for (int t = 0; t < trajectory.steps(); ++t) {
        QCOMPARE(episode.discounted_rewards[t], discount * trajectory.rewards[t]);
        total += episode.discounted_rewards[t];
        const bool acted = trajectory.failed_at == 0 || t + 1 < trajectory.failed_at;
        if (acted) {
          const Eigen::Vector2d s(trajectory.states[2 * t], trajectory.states[2 * t + 1]);
          const double a = trajectory.actions[t];
          running += (a - problem.K.row(0).dot(s)) * s / (problem.sigma * problem.sigma);
        }
        for (int k = 0; k < d; ++k) {
          // The same sums in a different association order: 1e-12 relative to the running
          // sum's magnitude covers the rounding of a dozen terms.
          const double got = episode.cumulative_grad_log[t * d + k];
          QVERIFY2(std::abs(got - running[k]) <= 1e-12 * (1.0 + running.cwiseAbs().maxCoeff()),
                   qPrintable(QString::asprintf("step %d component %d: %.17g vs %.17g", t + 1,
                                                k, got, running[k])));
        }
        discount *= problem.gamma;
      }
      // R is the sum of the per-step discounted rewards (the same additions in the same order).
      QCOMPARE(episode.discounted_return, total);
      const double* last = episode.total_grad_log(d);
      QCOMPARE(last, episode.cumulative_grad_log.data() + (episode.steps() - 1) * d);
    }
  }
}

void EpisodeBatchTest::terminatingPlantFailure() {
  // NanAfterPlant: the state of step k = 6 is NaN, a plant failure found before any action is
  // drawn. A terminating reward: the episode has k steps, the last earns gamma^(k-1) r_fail,
  // and the last row repeats row k-1 (no action at step k).
  const int nan_step = 6, horizon = 12;
  const double gamma = 0.9, failure = -1e3;
  const NanAfterPlant plant(2.0, 0.8, 0.5, nan_step);
  const LinearGaussianPolicy policy(2, 1, 0.5);
  const QuadraticReward reward(Eigen::Vector2d(1.0, 0.0).asDiagonal(),
                               Eigen::MatrixXd::Constant(1, 1, 0.1), StateBox{}, failure);
  EpisodeModel model{&plant, &policy, &reward, horizon, gamma, 1.0};
  const Eigen::Vector2d theta(-0.3, 0.01);
  Rng rng(3);
  for (const GradientEpisode& episode : CollectEpisodes(model, theta.data(), 20, rng)) {
    QCOMPARE(episode.steps(), nan_step);
    QCOMPARE(episode.failed_at, nan_step);
    QCOMPARE(episode.discounted_rewards.back(), std::pow(gamma, nan_step - 1) * failure);
    for (int k = 0; k < 2; ++k) {
      QCOMPARE(episode.cumulative_grad_log[(nan_step - 1) * 2 + k],
               episode.cumulative_grad_log[(nan_step - 2) * 2 + k]);
    }
    for (double value : episode.cumulative_grad_log) QVERIFY(std::isfinite(value));
  }
}

void EpisodeBatchTest::nonTerminatingPlantFailureFreezesTheScore() {
  // The interval reward does not terminate: after the plant failure at step k every remaining
  // step earns r_fail with no action drawn, so the episode has n steps, rows k-1..n-1 all equal
  // row k-2, and R = sum_{t<k} gamma^(t-1) r_t + r_fail DiscountSum(gamma, k, n) as RunEpisode.
  const int nan_step = 5, horizon = 11;
  const double gamma = 0.95, failure = -10.0;
  const NanAfterPlant plant(1.0, 0.9, 0.5, nan_step);
  const LinearGaussianPolicy policy(2, 1, 0.5);
  const IntervalReward reward(StateBox{{{0, -100.0, 100.0}}}, failure);  // 0 before the failure
  EpisodeModel model{&plant, &policy, &reward, horizon, gamma, 1.0};
  const Eigen::Vector2d theta(-0.3, 0.01);
  Rng rng(4);
  for (const GradientEpisode& episode : CollectEpisodes(model, theta.data(), 20, rng)) {
    QCOMPARE(episode.steps(), horizon);
    QCOMPARE(episode.failed_at, nan_step);
    QCOMPARE(episode.discounted_return, failure * DiscountSum(gamma, nan_step, horizon));
    double discount = 1.0;
    for (int t = 1; t <= horizon; ++t) {
      QCOMPARE(episode.discounted_rewards[t - 1], t < nan_step ? 0.0 : discount * failure);
      discount *= gamma;
      if (t >= nan_step) {
        for (int k = 0; k < 2; ++k) {
          QCOMPARE(episode.cumulative_grad_log[(t - 1) * 2 + k],
                   episode.cumulative_grad_log[(nan_step - 2) * 2 + k]);
        }
      }
    }
  }
}

void EpisodeBatchTest::rewardFailureKeepsTheDrawnActionsScore() {
  // A step that fails because its reward is below the failure reward has drawn its action, and
  // that step's reward depends on it, so its score is counted. Here r_1 = -(s_1^2 + a_1^2) with
  // s_1 = 3 is always below -1: every episode fails at t = 1 with row 0 = grad log h(a_1 | s_1).
  LinearGaussianProblem problem;
  problem.A = Eigen::MatrixXd::Constant(1, 1, 1.0);
  problem.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  problem.W = Eigen::MatrixXd::Zero(1, 1);
  problem.m0 = Eigen::VectorXd::Constant(1, 3.0);
  problem.S0 = Eigen::MatrixXd::Zero(1, 1);
  problem.K = Eigen::MatrixXd::Constant(1, 1, -0.5);
  problem.sigma = 0.8;
  problem.Q = Eigen::MatrixXd::Constant(1, 1, 1.0);
  problem.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  problem.horizon = 10;
  problem.gamma = 0.9;
  const LinearGaussianRollout rollout(problem);
  const QuadraticReward reward(problem.Q, problem.C, StateBox{}, -1.0);
  EpisodeModel model = rollout.model();
  model.reward = &reward;
  const Eigen::VectorXd theta = problem.theta();
  Rng rng(9), replay(9);
  for (const GradientEpisode& episode : CollectEpisodes(model, theta.data(), 10, rng)) {
    QCOMPARE(episode.steps(), 1);
    QCOMPARE(episode.failed_at, 1);
    QCOMPARE(episode.discounted_return, -1.0);
    double s = 0.0, a = 0.0;
    rollout.plant().SampleInitialState(&s, replay);
    rollout.policy().SampleAction(theta.data(), &s, &a, replay);
    const double score = (a - theta[0] * s) * s / (problem.sigma * problem.sigma);
    QVERIFY(score != 0.0);
    QCOMPARE(episode.cumulative_grad_log[0], score);
  }
}

void EpisodeBatchTest::reusedBatchEqualsFreshBatch() {
  // The reusing overload must reset everything per episode: a batch first filled with longer,
  // failing, differently sized episodes and then refilled equals a fresh batch bit for bit.
  const LinearGaussianProblem problem = BatchProblem();
  const LinearGaussianRollout rollout(problem);
  const QuadraticReward bounded(problem.Q, problem.C, StateBox{{{0, -1.6, 1.6}}}, -50.0);
  EpisodeModel failing = rollout.model();
  failing.reward = &bounded;
  EpisodeModel plain = rollout.model();
  const Eigen::VectorXd theta = problem.theta();
  std::vector<GradientEpisode> reused;
  Rng warm(1);
  CollectEpisodes(failing, theta.data(), 80, warm, reused);
  for (const EpisodeModel& model : {plain, failing}) {
    for (int episodes : {50, 120}) {
      Rng fresh_rng(11), reused_rng(11);
      const std::vector<GradientEpisode> fresh =
          CollectEpisodes(model, theta.data(), episodes, fresh_rng);
      CollectEpisodes(model, theta.data(), episodes, reused_rng, reused);
      QCOMPARE(reused.size(), fresh.size());
      for (std::size_t e = 0; e < fresh.size(); ++e) {
        QCOMPARE(reused[e].discounted_return, fresh[e].discounted_return);
        QCOMPARE(reused[e].failed_at, fresh[e].failed_at);
        QVERIFY(reused[e].discounted_rewards == fresh[e].discounted_rewards);
        QVERIFY(reused[e].cumulative_grad_log == fresh[e].cumulative_grad_log);
      }
    }
  }
}

void EpisodeBatchTest::invalidInputsThrow() {
  const LinearGaussianProblem problem = BatchProblem();
  const LinearGaussianRollout rollout(problem);
  const Eigen::VectorXd theta = problem.theta();
  Rng rng(1);
  const LinearGaussianPolicy noiseless(2, 1, 0.0);
  EpisodeModel model = rollout.model();
  model.policy = &noiseless;
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, CollectEpisodes(model, theta.data(), 5, rng));
  model = rollout.model();
  model.horizon = 0;
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, CollectEpisodes(model, theta.data(), 5, rng));
  model = rollout.model();
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, CollectEpisodes(model, theta.data(), -1, rng));
  QVERIFY(CollectEpisodes(model, theta.data(), 0, rng).empty());
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::EpisodeBatchTest)
#include "episode_batch_test.moc"
