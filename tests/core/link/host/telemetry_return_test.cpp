// The return of a device episode computed from its telemetry (link/host/telemetry_return.h)
// against the simulator's own return for the same trajectory: with the trajectory's doubles it
// is the simulator's return (the same arithmetic, only t computed as (t-1) dt instead of summed);
// with the float32 values the wire carries it is within a bound derived from float rounding;
// failures (terminating and frozen) give the same failure step and return as the simulator.

#include <QTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "link/host/telemetry_return.h"
#include "plants/pantograph/pantograph.h"
#include "rewards/interval_reward.h"
#include "rollout/episode.h"

namespace bps {
namespace {

using link::EpisodeTick;

// The chapter 6 experiment, 1 s episodes.
Experiment Chapter6(int horizon) {
  Experiment experiment = ParseExperiment(*PresetJson("pantograph-ch6-pmmh"));
  experiment.horizon = horizon;
  return experiment;
}

// The ticks the device would send for a simulated trajectory: q, q_dot from the state, the
// action as taken; rounded to float32 when `as_float` (TelemetrySample's fields).
std::vector<EpisodeTick> TicksOf(const Trajectory& trajectory, bool as_float) {
  std::vector<EpisodeTick> ticks;
  const auto round = [as_float](double value) {
    return as_float ? static_cast<double>(static_cast<float>(value)) : value;
  };
  for (int t = 0; t < trajectory.steps(); ++t) {
    const double* s = &trajectory.states[t * trajectory.state_dim];
    const double* a = &trajectory.actions[t * trajectory.action_dim];
    ticks.push_back({round(s[PantographPlant::kQ1]), round(s[PantographPlant::kQ2]),
                     round(s[PantographPlant::kQ1Dot]), round(s[PantographPlant::kQ2Dot]),
                     round(a[0]), round(a[1])});
  }
  return ticks;
}

// The reward of tick t as a function of its six telemetry values.
double TickReward(const PantographPlant& plant, const Reward& reward, int t,
                  const std::array<double, 6>& v) {
  double s[PantographPlant::kStateDim];
  plant.MakeState(v[0], v[1], v[2], v[3], (t - 1) * plant.dt(), s);
  const double a[2] = {v[4], v[5]};
  return reward.Evaluate(s, a);
}

// A first-order bound on |R(float ticks) - R(double ticks)|: each telemetry value v_i is
// rounded to float32 with a relative error of at most 2^-24, so r_t moves by at most
// sum_i |dr_t/dv_i| |v_i| 2^-24; the partial derivatives by central differences with a step of
// 1e-6 |v_i| (1e-9 absolute near zero). The factor 2 covers the second-order terms and the
// difference quotients' own error, both orders of magnitude smaller for steps this size.
double FloatRoundingBound(const PantographPlant& plant, const Reward& reward, double gamma,
                          const std::vector<EpisodeTick>& ticks) {
  double bound = 0.0;
  double discount = 1.0;
  for (int t = 1; t <= static_cast<int>(ticks.size()); ++t) {
    const EpisodeTick& k = ticks[t - 1];
    const std::array<double, 6> v = {k.q1, k.q2, k.q1_dot, k.q2_dot, k.a_x, k.a_y};
    double step = 0.0;
    for (int i = 0; i < 6; ++i) {
      const double h = std::max(1e-6 * std::abs(v[i]), 1e-9);
      std::array<double, 6> up = v, down = v;
      up[i] += h;
      down[i] -= h;
      const double derivative =
          (TickReward(plant, reward, t, up) - TickReward(plant, reward, t, down)) / (2.0 * h);
      step += std::abs(derivative) * std::abs(v[i]) * 0x1.0p-24;
    }
    bound += discount * step;
    discount *= gamma;
  }
  return 2.0 * bound;
}

class TelemetryReturnTest : public QObject {
  Q_OBJECT

 private slots:
  void DoubleTicksGiveTheSimulatorsReturn() {
    const ExperimentModel model(Chapter6(1000));
    const auto& plant = dynamic_cast<const PantographPlant&>(model.plant());
    const double theta[4] = {300.0, 300.0, 3.0, 3.0};
    Rng rng(7);
    const Trajectory trajectory = SimulateEpisode(model.episode(), theta, rng);
    QCOMPARE(trajectory.failed_at, 0);
    const link::TelemetryReturn result =
        link::ReturnFromTelemetry(plant, model.reward(), 0.999, 1000, TicksOf(trajectory, false));
    QVERIFY(result.complete);
    QCOMPARE(result.episode.failed_at, 0);
    // The only difference is the time, (t-1) dt against a running sum of dt: a few ulps of t,
    // so a reference point a few 1e-16 m apart; 1e-12 relative leaves room for that alone.
    QVERIFY2(std::abs(result.episode.discounted_return - trajectory.discounted_return) <=
                 1e-12 * std::abs(trajectory.discounted_return),
             qPrintable(QString("%1 vs %2").arg(result.episode.discounted_return, 0, 'g', 17)
                            .arg(trajectory.discounted_return, 0, 'g', 17)));
  }

  void FloatTicksAreWithinTheRoundingBound() {
    const ExperimentModel model(Chapter6(2000));
    const auto& plant = dynamic_cast<const PantographPlant&>(model.plant());
    const double theta[4] = {150.0, 400.0, 2.0, 5.0};
    Rng rng(11);
    const Trajectory trajectory = SimulateEpisode(model.episode(), theta, rng);
    QCOMPARE(trajectory.failed_at, 0);
    const std::vector<EpisodeTick> ticks = TicksOf(trajectory, true);
    Trajectory recording;
    const link::TelemetryReturn result =
        link::ReturnFromTelemetry(plant, model.reward(), 0.999, 2000, ticks, &recording);
    QVERIFY(result.complete);
    const double bound = FloatRoundingBound(plant, model.reward(), 0.999, ticks);
    const double error = std::abs(result.episode.discounted_return - trajectory.discounted_return);
    QVERIFY2(error <= bound, qPrintable(QString("error %1 > bound %2 (R = %3)")
                                            .arg(error).arg(bound)
                                            .arg(trajectory.discounted_return)));
    // The bound is a real constraint, not a tautology: it is far below |R| (a wrong step or a
    // wrong time would move R by much more).
    QVERIFY(bound < 1e-3 * std::abs(trajectory.discounted_return));
    QCOMPARE(recording.steps(), 2000);
    QCOMPARE(recording.discounted_return, result.episode.discounted_return);
  }

  void MissingTicksAreNotAReturn() {
    const ExperimentModel model(Chapter6(500));
    const auto& plant = dynamic_cast<const PantographPlant&>(model.plant());
    const double theta[4] = {300.0, 300.0, 3.0, 3.0};
    Rng rng(3);
    std::vector<EpisodeTick> ticks = TicksOf(SimulateEpisode(model.episode(), theta, rng), true);
    ticks.pop_back();
    const link::TelemetryReturn result =
        link::ReturnFromTelemetry(plant, model.reward(), 0.999, 500, ticks);
    QVERIFY(!result.complete);
  }

  void TerminatingFailureMatchesTheSimulator() {
    // Negative stiffness pushes the end effector away from the circle: the 20 mm error box
    // of the chapter 6 reward fails the episode (a terminating failure).
    const ExperimentModel model(Chapter6(3000));
    const auto& plant = dynamic_cast<const PantographPlant&>(model.plant());
    const double theta[4] = {-400.0, -400.0, 0.0, 0.0};
    Rng rng(5);
    const Trajectory trajectory = SimulateEpisode(model.episode(), theta, rng);
    QVERIFY(trajectory.failed_at > 1);
    // The device runs on until StopEpisode arrives: ticks after the failure are ignored, so
    // give the function some (repeats of the last state) after it.
    std::vector<EpisodeTick> ticks = TicksOf(trajectory, false);
    for (int k = 0; k < 20; ++k) ticks.push_back(ticks.back());
    const link::TelemetryReturn result =
        link::ReturnFromTelemetry(plant, model.reward(), 0.999, 3000, ticks);
    QVERIFY(result.complete);
    QCOMPARE(result.episode.failed_at, trajectory.failed_at);
    QVERIFY(std::abs(result.episode.discounted_return - trajectory.discounted_return) <=
            1e-12 * std::abs(trajectory.discounted_return));  // as in the first test
    QVERIFY(link::IsFailureTick(plant, model.reward(), trajectory.failed_at,
                                ticks[trajectory.failed_at - 1]));
    QVERIFY(!link::IsFailureTick(plant, model.reward(), 1, ticks[0]));
  }

  void FrozenFailureChargesEveryRemainingStep() {
    // A non-terminating reward (interval, 0 inside, -10 per step after a failure) and the
    // plant's own failure (its workspace box) under the same destabilising gains.
    Experiment experiment = Chapter6(3000);
    experiment.plant.As<PantographParameters>().workspace_x_min = -0.03;
    experiment.plant.As<PantographParameters>().workspace_x_max = 0.03;
    const ExperimentModel model(experiment);
    const auto& plant = dynamic_cast<const PantographPlant&>(model.plant());
    const IntervalReward reward(StateBox{}, -10.0);
    EpisodeModel episode = model.episode();
    episode.reward = &reward;
    const double theta[4] = {-400.0, -400.0, 0.0, 0.0};
    Rng rng(5);
    const Trajectory trajectory = SimulateEpisode(episode, theta, rng);
    QVERIFY(trajectory.failed_at > 1);
    std::vector<EpisodeTick> ticks = TicksOf(trajectory, false);
    ticks.resize(trajectory.failed_at);  // the host stopped the device there
    Trajectory recording;
    const link::TelemetryReturn result =
        link::ReturnFromTelemetry(plant, reward, 0.999, 3000, ticks, &recording);
    QVERIFY(result.complete);
    QCOMPARE(result.episode.failed_at, trajectory.failed_at);
    QCOMPARE(recording.steps(), trajectory.steps());  // frozen steps up to the horizon
    const double expected = -10.0 * DiscountSum(0.999, trajectory.failed_at, 3000);
    // Inside the box the interval reward is exactly 0, so R is the failure part alone; the
    // simulator sums it step by step, this function in closed form: 1e-12 relative is
    // rounding over 3000 terms.
    QVERIFY(std::abs(result.episode.discounted_return - expected) <= 1e-12 * std::abs(expected));
    QVERIFY(std::abs(trajectory.discounted_return - expected) <= 1e-12 * std::abs(expected));
  }
};

}  // namespace
}  // namespace bps

QTEST_APPLESS_MAIN(bps::TelemetryReturnTest)
#include "telemetry_return_test.moc"
