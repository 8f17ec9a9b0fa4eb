// The animation's time base: which sample is shown when (exact row lookup at t = k dt, linear
// interpolation between samples, zero-order-hold actions) and the playback clock (speed factor,
// looping, clamping), all against values worked out by hand.

#include <QTest>

#include <cmath>
#include <limits>

#include "animation/playback_clock.h"

namespace bps::widgets {
namespace {

// Two states per row: row k holds (k, 10 k) for k = 0..rows-1, action k holds -k.
Trajectory Ramp(int rows, double dt) {
  Trajectory trajectory;
  trajectory.state_dim = 2;
  trajectory.action_dim = 1;
  trajectory.dt = dt;
  for (int k = 0; k < rows; ++k) {
    trajectory.states.push_back(k);
    trajectory.states.push_back(10.0 * k);
    trajectory.actions.push_back(-k);
    trajectory.rewards.push_back(0.0);
  }
  return trajectory;
}

}  // namespace

class PlaybackClockTest : public QObject {
  Q_OBJECT

 private slots:
  void DurationIsLastSampleTime() {
    QCOMPARE(RunDuration(Ramp(101, 0.01)), 1.0);
    QCOMPARE(RunDuration(Ramp(1, 0.01)), 0.0);
    QCOMPARE(RunDuration(Trajectory{}), 0.0);
    QCOMPARE(StateRows(Ramp(7, 0.5)), 7);
  }

  void RowAtIsExactOnSampleTimes() {
    // k * dt with dt = 0.01 is not exactly representable; the row must still be k, every time.
    const Trajectory trajectory = Ramp(1001, 0.01);
    for (int k = 0; k <= 1000; ++k) QCOMPARE(RowAt(trajectory, k * 0.01), k);
    QCOMPARE(RowAt(trajectory, 0.0149), 1);  // the last sample at or before t
    QCOMPARE(RowAt(trajectory, -3.0), 0);
    QCOMPARE(RowAt(trajectory, 99.0), 1000);
    QCOMPARE(RowAt(trajectory, std::numeric_limits<double>::quiet_NaN()), 0);
  }

  void StateIsInterpolatedBetweenSamples() {
    const Trajectory trajectory = Ramp(11, 0.1);
    double state[2];
    StateAt(trajectory, 0.25, state);  // a quarter of the way from row 2 to row 3
    // Linear interpolation of exactly representable endpoints: rounding only (1e-12).
    QVERIFY(std::abs(state[0] - 2.5) < 1e-12);
    QVERIFY(std::abs(state[1] - 25.0) < 1e-12);
    StateAt(trajectory, 5.0, state);  // past the end: the last sample
    QCOMPARE(state[0], 10.0);
    StateAt(trajectory, 0.3, state);  // on a sample: that sample exactly
    QCOMPARE(state[1], 30.0);
  }

  void NonFiniteNeighbourGivesNonFiniteState() {
    Trajectory trajectory = Ramp(5, 1.0);
    trajectory.states[2 * 3] = std::numeric_limits<double>::quiet_NaN();  // row 3, component 0
    double state[2];
    StateAt(trajectory, 2.5, state);
    QVERIFY(std::isnan(state[0]));
    QCOMPARE(state[1], 25.0);  // the other component is untouched
    StateAt(trajectory, 1.5, state);
    QVERIFY(std::isfinite(state[0]));
  }

  void ActionIsHeldOverItsStep() {
    const Trajectory trajectory = Ramp(11, 0.1);
    QCOMPARE(*ActionAt(trajectory, 0.25), -2.0);
    QCOMPARE(*ActionAt(trajectory, 0.3), -3.0);
    Trajectory no_actions = trajectory;
    no_actions.actions.clear();
    QVERIFY(ActionAt(no_actions, 0.25) == nullptr);
  }

  void ClockAdvancesAtItsSpeedAndLoops() {
    PlaybackClock clock;
    clock.SetDuration(10.0);
    clock.Advance(1.5);
    QCOMPARE(clock.time(), 1.5);
    clock.SetSpeed(4.0);
    clock.Advance(0.5);
    QCOMPARE(clock.time(), 3.5);
    clock.SetSpeed(0.25);
    clock.Advance(2.0);
    QCOMPARE(clock.time(), 4.0);
    clock.SetSpeed(2.0);
    clock.Advance(4.0);  // 4 + 8 = 12 s: looped to 2 s
    QCOMPARE(clock.time(), 2.0);
  }

  void ClockRejectsBadInput() {
    PlaybackClock clock;
    clock.SetDuration(2.0);
    clock.SetSpeed(0.0);
    clock.SetSpeed(-1.0);
    clock.SetSpeed(std::numeric_limits<double>::infinity());
    QCOMPARE(clock.speed(), 1.0);
    clock.Advance(-1.0);
    clock.Advance(std::numeric_limits<double>::quiet_NaN());
    QCOMPARE(clock.time(), 0.0);
    clock.SetTime(5.0);
    QCOMPARE(clock.time(), 2.0);  // clamped
    clock.SetTime(std::numeric_limits<double>::quiet_NaN());
    QCOMPARE(clock.time(), 0.0);
  }

  void NewDurationKeepsTimeWrapped() {
    PlaybackClock clock;
    clock.SetDuration(10.0);
    clock.SetTime(7.0);
    clock.SetDuration(8.0);
    QCOMPARE(clock.time(), 7.0);  // still inside: kept
    clock.SetDuration(5.0);
    QCOMPARE(clock.time(), 2.0);  // 7 mod 5
    clock.SetDuration(0.0);
    QCOMPARE(clock.time(), 0.0);
    clock.Advance(1.0);
    QCOMPARE(clock.time(), 0.0);  // a single-sample run stays on its sample
  }
};

}  // namespace bps::widgets

QTEST_GUILESS_MAIN(bps::widgets::PlaybackClockTest)
#include "playback_clock_test.moc"
