// The tracking figures (metrics/tracking.h) on trajectories whose answers are known by hand:
// errors of (3, 4) mm in magnitude give RMSE_x 3, RMSE_y 4 and RMSE 5 mm whatever their
// signs; max_steps limits the steps the figures are over; bad indices or no steps give NaN.
// Then a simulated noise-free pantograph run: the Euclidean RMSE lies between the larger
// per-axis RMSE and their sum, and is the root of the sum of their squares.

#include <QTest>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "metrics/test_run.h"
#include "metrics/tracking.h"
#include "rollout/episode.h"

namespace bps {
namespace {

// Rounding of a few sums and one sqrt of numbers of order 1e-5: far below 1e-12 mm.
constexpr double kTolerance = 1e-12;

// state_dim 3 with e_x at 0 and e_y at 2 (index 1 a decoy of 1 m, which must be ignored).
Trajectory ErrorTrajectory(const std::vector<double>& e_x, const std::vector<double>& e_y) {
  Trajectory trajectory;
  trajectory.state_dim = 3;
  trajectory.action_dim = 1;
  trajectory.dt = 0.001;
  for (std::size_t t = 0; t < e_x.size(); ++t) {
    trajectory.states.insert(trajectory.states.end(), {e_x[t], 1.0, e_y[t]});
    trajectory.actions.push_back(0.0);
    trajectory.rewards.push_back(0.0);
  }
  return trajectory;
}

PlanarTracking Indices(int x, int y) {
  PlanarTracking tracking;
  tracking.error_x = x;
  tracking.error_y = y;
  return tracking;
}

}  // namespace

class TrackingTest : public QObject {
  Q_OBJECT

 private slots:
  void knownErrors();
  void maxStepsLimitsTheSteps();
  void badInputGivesNan();
  void simulatedPantographRun();
};

void TrackingTest::knownErrors() {
  const Trajectory trajectory =
      ErrorTrajectory({3e-3, -3e-3, 3e-3, -3e-3}, {4e-3, 4e-3, -4e-3, 4e-3});
  const TrackingMetrics m = ComputeTracking(trajectory, Indices(0, 2));
  QCOMPARE(m.steps, 4);
  QVERIFY(std::abs(m.rmse_x_mm - 3.0) < kTolerance);
  QVERIFY(std::abs(m.rmse_y_mm - 4.0) < kTolerance);
  QVERIFY(std::abs(m.rmse_mm - 5.0) < kTolerance);
  // IAE = sum |e| dt: 4 steps of 3 mm and of 4 mm at dt = 1 ms.
  QVERIFY(std::abs(m.iae_x_mm_s - 0.012) < kTolerance);
  QVERIFY(std::abs(m.iae_y_mm_s - 0.016) < kTolerance);
}

void TrackingTest::maxStepsLimitsTheSteps() {
  // The first two steps have |e| = 5 mm, the last two 50 mm.
  const Trajectory trajectory =
      ErrorTrajectory({3e-3, 3e-3, 30e-3, 30e-3}, {4e-3, -4e-3, 40e-3, 40e-3});
  const TrackingMetrics first_two = ComputeTracking(trajectory, Indices(0, 2), 2);
  QCOMPARE(first_two.steps, 2);
  QVERIFY(std::abs(first_two.rmse_mm - 5.0) < kTolerance);
  // sqrt((2 * 25 + 2 * 2500) / 4) mm over all four; max_steps 0 or beyond the end: all.
  const double all = std::sqrt((2 * 25.0 + 2 * 2500.0) / 4);
  for (int max_steps : {0, -1, 4, 10}) {
    const TrackingMetrics m = ComputeTracking(trajectory, Indices(0, 2), max_steps);
    QCOMPARE(m.steps, 4);
    QVERIFY(std::abs(m.rmse_mm - all) < 1e-10);  // the same rounding on a 50 mm scale
  }
}

void TrackingTest::badInputGivesNan() {
  const Trajectory trajectory = ErrorTrajectory({1e-3}, {1e-3});
  for (const PlanarTracking& bad : {Indices(-1, 2), Indices(0, 3), Indices(7, -4)}) {
    const TrackingMetrics m = ComputeTracking(trajectory, bad);
    QVERIFY(std::isnan(m.rmse_mm) && std::isnan(m.rmse_x_mm) && std::isnan(m.rmse_y_mm));
    QVERIFY(std::isnan(m.iae_x_mm_s) && std::isnan(m.iae_y_mm_s));
  }
  const TrackingMetrics empty = ComputeTracking(Trajectory{}, Indices(0, 2));
  QCOMPARE(empty.steps, 0);
  QVERIFY(std::isnan(empty.rmse_mm));
  // Rewards without their states (a malformed recording) are refused, not read past the end.
  Trajectory short_states = ErrorTrajectory({1e-3, 1e-3}, {1e-3, 1e-3});
  short_states.states.resize(3);
  QVERIFY(std::isnan(ComputeTracking(short_states, Indices(0, 2)).rmse_mm));
}

void TrackingTest::simulatedPantographRun() {
  const ExperimentModel model(ParseExperiment(*PresetJson("pantograph-ch6-pmmh")));
  const std::optional<PlanarTracking> tracking = model.plant().task().tracking;
  QVERIFY(tracking.has_value());
  // Kp 100 N/m, Kd 1 N s/m in x and y (the chapter 6 chain's start) in a noise-free test run
  // from home.
  Eigen::VectorXd theta(4);
  theta << 100.0, 100.0, 1.0, 1.0;
  const TestRunScore score = ScoreTestRun(model, theta);
  const TrackingMetrics m = ComputeTracking(score.trajectory, *tracking);
  QCOMPARE(m.steps, score.trajectory.steps());
  QVERIFY(m.steps > 0);
  QVERIFY(std::isfinite(m.rmse_mm) && m.rmse_mm > 0.0);
  const double root_sum = std::hypot(m.rmse_x_mm, m.rmse_y_mm);
  QVERIFY(std::abs(m.rmse_mm - root_sum) < 1e-9 * root_sum);  // rounding, relative
  QVERIFY(m.rmse_mm >= std::max(m.rmse_x_mm, m.rmse_y_mm));
  QVERIFY(m.rmse_mm <= m.rmse_x_mm + m.rmse_y_mm);
  qInfo("pantograph-ch6-pmmh initial gains, simulated test run: RMSE %.4g mm over %d steps",
        m.rmse_mm, m.steps);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::TrackingTest)
#include "tracking_test.moc"
