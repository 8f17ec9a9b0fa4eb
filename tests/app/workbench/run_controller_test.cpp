// RunController and its worker thread, driven as the GUI drives them (an event loop, queued
// signals): records arrive, pause holds, StepOnce adds exactly one, resume, stop, restart
// repeats the same seed's records, the throttle slows, a bad experiment fails with its message,
// an error in the run fails too, destruction mid-run is clean, and test runs appear.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/presets/presets.h"
#include "headless_speed.h"
#include "run_buffer.h"
#include "run_controller.h"
#include "test_run_simulation.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps::workbench {
namespace {

using State = RunController::State;

// The linear-Gaussian preset: 2 parameters, 100 particles, horizon 50, a step of well under a
// millisecond. `iterations` large keeps a run going for the whole of a test.
Experiment LinearGaussian(int iterations, std::uint64_t seed = 7) {
  Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
  PmmhOf(experiment).mh.iterations = iterations;
  experiment.seed = seed;
  ValidateExperiment(experiment);
  return experiment;
}

constexpr int kLongRun = 100000;

// Waits (spinning the event loop) until the worker has taken no step for a while: a Pause
// takes effect between steps, so one step in progress may still land.
int SettledSize(const RunController& controller) {
  int size = controller.buffer().size();
  for (;;) {
    QTest::qWait(150);
    const int now = controller.buffer().size();
    if (now == size) return size;
    size = now;
  }
}

// A runner that behaves like the real one and throws from its `fail_at`-th Step().
class ThrowingRunner final : public ExperimentRunner {
 public:
  ThrowingRunner(const ExperimentModel& model, int fail_at)
      : inner_(ExperimentRunner::Make(model)), fail_at_(fail_at) {
    parameter_names_ = inner_->parameter_names();
  }
  void Initialize() override { inner_->Initialize(); }
  const IterationRecord& Step() override {
    if (inner_->iterations_done() + 1 == fail_at_) {
      throw std::runtime_error("particle filter: test failure at iteration " +
                               std::to_string(fail_at_));
    }
    return inner_->Step();
  }
  bool done() const override { return inner_->done(); }
  int iterations_done() const override { return inner_->iterations_done(); }
  int iterations_total() const override { return inner_->iterations_total(); }
  const std::vector<IterationRecord>& records() const override { return inner_->records(); }
  RunObjective objective() const override { return inner_->objective(); }
  double acceptance() const override { return inner_->acceptance(); }
  Eigen::VectorXd PointEstimate() const override { return inner_->PointEstimate(); }
  int rollouts_per_iteration() const override { return inner_->rollouts_per_iteration(); }
  std::vector<std::string> value_columns() const override { return inner_->value_columns(); }
  std::string SummaryFields(double seconds) const override {
    return inner_->SummaryFields(seconds);
  }
  std::string Report(double seconds) const override { return inner_->Report(seconds); }

 private:
  std::unique_ptr<ExperimentRunner> inner_;
  int fail_at_;
};

void CompareRows(const RunRows& a, const RunRows& b) {
  QCOMPARE(a.size(), b.size());
  QCOMPARE(a.iteration, b.iteration);
  QCOMPARE(a.theta, b.theta);
  QCOMPARE(a.objective, b.objective);
  QCOMPARE(a.accepted, b.accepted);
  QCOMPARE(a.running_acceptance, b.running_acceptance);
}

}  // namespace

class RunControllerTest : public QObject {
  Q_OBJECT

 private slots:
  void RecordsArriveWhileRunning() {
    RunController controller;
    QCOMPARE(controller.state(), State::kIdle);
    QSignalSpy states(&controller, &RunController::stateChanged);
    QSignalSpy progress(&controller, &RunController::progress);
    QVERIFY(controller.Start(LinearGaussian(kLongRun)));
    QCOMPARE(controller.state(), State::kRunning);
    QCOMPARE(states.count(), 1);
    QCOMPARE(states.at(0).at(0).value<State>(), State::kRunning);
    QTRY_VERIFY(controller.buffer().size() > 20);
    QTRY_VERIFY(progress.count() >= 2);
    const QList<QVariant> last = progress.last();
    QCOMPARE(last.at(1).toInt(), kLongRun);
    QVERIFY(last.at(0).toInt() > 0);
    const RunInfo info = controller.buffer().info();
    QCOMPARE(info.parameter_names.size(), std::size_t{2});
    QCOMPARE(info.objective_name, std::string("log_J_hat"));
    QVERIFY(info.has_acceptance);
    const RunRows rows = controller.buffer().ReadAll();
    for (int i = 0; i < rows.size(); ++i) QCOMPARE(rows.iteration[i], i);  // PMMH: 0, 1, ...
  }

  void PauseStepResumeStop() {
    RunController controller;
    QSignalSpy stopped(&controller, &RunController::stopped);
    QSignalSpy progress(&controller, &RunController::progress);
    QVERIFY(controller.Start(LinearGaussian(kLongRun)));
    QTRY_VERIFY(controller.buffer().size() > 10);
    controller.Pause();
    QCOMPARE(controller.state(), State::kPaused);
    const int paused_size = SettledSize(controller);
    QTest::qWait(300);
    QCOMPARE(controller.buffer().size(), paused_size);  // nothing grows while paused

    progress.clear();
    QVERIFY(controller.StepOnce());
    QTRY_COMPARE(controller.buffer().size(), paused_size + 1);
    QTest::qWait(200);
    QCOMPARE(controller.buffer().size(), paused_size + 1);  // exactly one
    // The step is reported at once, paused or not: done counts iterations, rows include 0.
    QTRY_VERIFY(progress.count() >= 1);
    QCOMPARE(progress.last().at(0).toInt(), paused_size);
    QVERIFY(controller.StepOnce());
    QVERIFY(controller.StepOnce());
    QTRY_COMPARE(controller.buffer().size(), paused_size + 3);
    QCOMPARE(controller.state(), State::kPaused);

    controller.Resume();
    QCOMPARE(controller.state(), State::kRunning);
    QVERIFY(!controller.StepOnce());  // only while paused
    QTRY_VERIFY(controller.buffer().size() > paused_size + 20);

    controller.Stop();
    QCOMPARE(controller.state(), State::kStopped);
    QTRY_COMPARE(stopped.count(), 1);
    const int stopped_size = controller.buffer().size();
    QTest::qWait(200);
    QCOMPARE(controller.buffer().size(), stopped_size);
    QVERIFY(stopped_size < kLongRun);
    QCOMPARE(controller.state(), State::kStopped);
  }

  void StartPausedThenStepToTheEnd() {
    RunController controller;
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(controller.Start(LinearGaussian(3), /*paused=*/true));
    QCOMPARE(controller.state(), State::kPaused);
    QTRY_COMPARE(controller.buffer().size(), 1);  // Initialize() evaluated iteration 0 only
    QTest::qWait(100);
    QCOMPARE(controller.buffer().size(), 1);
    for (int step = 1; step <= 3; ++step) {
      QVERIFY(controller.StepOnce());
      QTRY_COMPARE(controller.buffer().size(), step + 1);
    }
    QTRY_COMPARE(finished.count(), 1);
    QCOMPARE(controller.state(), State::kFinished);
    QVERIFY(!controller.StepOnce());
  }

  void RestartRepeatsTheSeedsRecords() {
    const Experiment experiment = LinearGaussian(300);
    RunController controller;
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(controller.Start(experiment));
    // Read incrementally as the GUI does, to prove ReadNew loses and repeats nothing.
    RunCursor cursor;
    RunRows incremental;
    while (finished.count() == 0) {
      QTest::qWait(5);
      const RunRows fresh = controller.buffer().ReadNew(&cursor);
      if (fresh.restarted) {
        incremental = fresh;
      } else {
        incremental.Append(fresh);
      }
      QVERIFY(controller.state() != State::kFailed);
    }
    incremental.Append(controller.buffer().ReadNew(&cursor));
    QCOMPARE(controller.state(), State::kFinished);
    const RunRows first = controller.buffer().ReadAll();
    QCOMPARE(first.size(), 301);
    CompareRows(incremental, first);

    // The same run on this thread: the buffer's columns are the runner's records.
    const ExperimentModel model(experiment);
    std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
    runner->Initialize();
    while (!runner->done()) runner->Step();
    int accepted = 0;
    for (int i = 0; i <= 300; ++i) {
      const IterationRecord& record = runner->records()[i];
      QCOMPARE(first.iteration[i], record.iteration);
      QCOMPARE(first.theta[0][i], record.theta[0]);
      QCOMPARE(first.theta[1][i], record.theta[1]);
      QCOMPARE(first.objective[i], record.objective);
      QCOMPARE(first.accepted[i] != 0, record.accepted);
      accepted += record.accepted ? 1 : 0;
    }
    QCOMPARE(first.running_acceptance.back(), runner->acceptance());
    QCOMPARE(first.running_acceptance.back(), accepted / 300.0);

    QVERIFY(controller.Start(experiment));  // again, from Finished
    QTRY_COMPARE(finished.count(), 2);
    CompareRows(controller.buffer().ReadAll(), first);
    QVERIFY(controller.buffer().ReadNew(&cursor).restarted);  // readers see the new run
  }

  void StartWhileRunningRestarts() {
    RunController controller;
    QVERIFY(controller.Start(LinearGaussian(kLongRun)));
    QTRY_VERIFY(controller.buffer().size() > 50);
    const std::uint64_t first_run = controller.buffer().info().run;
    QVERIFY(controller.Start(LinearGaussian(kLongRun, 8)));
    QCOMPARE(controller.state(), State::kRunning);
    QCOMPARE(controller.buffer().info().run, first_run + 1);
    QTRY_VERIFY(controller.buffer().size() > 5);
    const RunRows rows = controller.buffer().ReadAll();
    QCOMPARE(rows.iteration.front(), 0);  // the old run left nothing behind
  }

  void ThrottleSlowsTheRun() {
    RunController controller;
    QSignalSpy progress(&controller, &RunController::progress);
    // 25 iterations per second against thousands at full speed (a step is ~0.1 ms).
    controller.SetThrottle(25.0);
    QCOMPARE(controller.throttle(), 25.0);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(controller.Start(LinearGaussian(kLongRun)));
    QTest::qWait(1200);
    const int iterations = controller.buffer().size() - 1;
    const double seconds = clock.elapsed() / 1000.0;
    // At most one step per 40 ms from the start (plus the first, taken at once).
    QVERIFY2(iterations <= 25.0 * seconds + 1.0, qPrintable(QString::number(iterations)));
    QVERIFY(iterations >= 5);  // it runs, if slowly (a lax floor: the machine is shared)
    // Progress comes at most every 100 ms (10 Hz) plus the one after Initialize.
    QVERIFY2(progress.count() <= seconds / 0.1 + 2, qPrintable(QString::number(progress.count())));
    QVERIFY(progress.count() >= 3);
    const double rate = progress.last().at(2).toDouble();
    QVERIFY2(rate > 0.0 && rate <= 30.0, qPrintable(QString::number(rate)));
    const double seconds_left = progress.last().at(3).toDouble();
    QVERIFY(seconds_left > (kLongRun - iterations) / 30.0);

    // Back to full speed: the run races ahead.
    const int throttled_size = controller.buffer().size();
    controller.SetThrottle(0.0);
    QTRY_VERIFY(controller.buffer().size() > throttled_size + 200);
  }

  void FullSpeedProgressIsAtMostTenHertz() {
    RunController controller;
    QSignalSpy progress(&controller, &RunController::progress);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(controller.Start(LinearGaussian(kLongRun)));
    QTest::qWait(1000);
    controller.Pause();
    const double seconds = clock.elapsed() / 1000.0;
    QTest::qWait(100);
    // Every 100 ms at most, plus the one after Initialize and one in flight at the pause.
    QVERIFY2(progress.count() <= seconds / 0.1 + 3, qPrintable(QString::number(progress.count())));
    QVERIFY(progress.count() >= 3);
    const double rate = progress.last().at(2).toDouble();
    QVERIFY(rate > 100.0);  // a step is well under 10 ms even on a loaded machine
  }

  void BadExperimentFailsWithItsMessage() {
    RunController controller;
    QSignalSpy failed(&controller, &RunController::failed);
    Experiment bad = LinearGaussian(10);
    PmmhOf(bad).mh.proposal_cov = Eigen::MatrixXd::Identity(3, 3);
    QVERIFY(!controller.Start(bad));
    QCOMPARE(controller.state(), State::kFailed);
    QCOMPARE(failed.count(), 1);
    const QString message = failed.at(0).at(0).toString();
    QVERIFY2(message.startsWith("algorithm.proposal_cov: "), qPrintable(message));
    QCOMPARE(controller.last_error(), message);
    // The controller is still usable.
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(controller.Start(LinearGaussian(5)));
    QTRY_COMPARE(finished.count(), 1);
    QVERIFY(controller.last_error().isEmpty());
  }

  void ErrorInTheRunFails() {
    RunController controller;
    QSignalSpy failed(&controller, &RunController::failed);
    auto model = std::make_unique<const ExperimentModel>(LinearGaussian(100));
    auto runner = std::make_unique<ThrowingRunner>(*model, 7);
    QVERIFY(controller.StartRunner(std::move(model), std::move(runner)));
    QTRY_COMPARE(failed.count(), 1);
    QCOMPARE(controller.state(), State::kFailed);
    QCOMPARE(failed.at(0).at(0).toString(),
             QString("particle filter: test failure at iteration 7"));
    QCOMPARE(controller.buffer().size(), 7);  // iterations 0..6 were recorded
  }

  void DestroyingMidRunIsClean() {
    // Running at full speed, paused (waiting on the condition variable), and throttled to one
    // step per 10 s (waiting with a deadline): each must wake and join promptly.
    for (int mode = 0; mode < 3; ++mode) {
      auto controller = std::make_unique<RunController>();
      if (mode == 2) controller->SetThrottle(0.1);
      QVERIFY(controller->Start(LinearGaussian(kLongRun)));
      QTRY_VERIFY(controller->buffer().size() >= (mode == 2 ? 2 : 20));
      if (mode == 1) controller->Pause();
      QElapsedTimer clock;
      clock.start();
      controller.reset();
      QVERIFY2(clock.elapsed() < 1000, qPrintable(QString::number(clock.elapsed())));
      QTest::qWait(50);  // reports queued for the dead controller must be dropped
    }
  }

  void TestRunsAppear() {
    RunController controller;
    QSignalSpy updated(&controller, &RunController::testRunUpdated);
    controller.SetTestRunInterval(std::chrono::milliseconds(150));
    const Experiment experiment = LinearGaussian(kLongRun);
    QVERIFY(controller.Start(experiment));
    QTRY_VERIFY(updated.count() >= 3);  // the start's, then every 150 ms
    std::uint64_t seen = 0;
    std::optional<TestRun> test_run = controller.buffer().NewTestRun(&seen);
    QVERIFY(test_run.has_value());
    QVERIFY(test_run->iteration > 0);
    QCOMPARE(test_run->theta.size(), Eigen::Index{2});
    // The linear-Gaussian plant never fails: the whole horizon, 50 steps of 2 states.
    const Trajectory& trajectory = test_run->trajectory;
    QCOMPARE(trajectory.steps(), 50);
    QCOMPARE(trajectory.state_dim, 2);
    QCOMPARE(static_cast<int>(trajectory.states.size()), 100);
    // Noise-free: each action is the policy mean at its state.
    const ExperimentModel model(experiment);
    for (int t = 0; t < trajectory.steps(); ++t) {
      double mean = 0.0;
      model.policy().Mean(test_run->theta.data(), &trajectory.states[2 * t], &mean);
      QCOMPARE(trajectory.actions[t], mean);
    }
    // Reproducible from (theta, seed): exactly SimulateTestRun's trajectory.
    const Trajectory again = SimulateTestRun(model, test_run->theta);
    QCOMPARE(again.states, trajectory.states);
    QCOMPARE(again.rewards, trajectory.rewards);
    // A later test run uses a later iteration and starts from the same state; so does a run
    // with another seed (the start is fixed, so runs are comparable).
    QTRY_VERIFY(controller.buffer().latest_test_run()->iteration > test_run->iteration);
    const std::optional<TestRun> later = controller.buffer().NewTestRun(&seen);
    QVERIFY(later.has_value());
    QCOMPARE(later->trajectory.states[0], trajectory.states[0]);
    QCOMPARE(later->trajectory.states[1], trajectory.states[1]);
    QVERIFY(controller.Start(LinearGaussian(kLongRun, 1234)));
    QTRY_VERIFY(controller.buffer().latest_test_run().has_value());
    const TestRun other = *controller.buffer().latest_test_run();
    QCOMPARE(other.trajectory.states[0], trajectory.states[0]);
    QCOMPARE(other.trajectory.states[1], trajectory.states[1]);
    controller.Stop();
    // The run's end stores a test run of its final point estimate.
    QSignalSpy stopped(&controller, &RunController::stopped);
    QTRY_COMPARE(stopped.count(), 1);
    const TestRun last = *controller.buffer().latest_test_run();
    QCOMPARE(last.iteration, controller.buffer().ReadAll().iteration.back());
  }

  void HeadlessSpeedIsMeasured() {
    const Experiment experiment = LinearGaussian(400);
    QElapsedTimer clock;
    clock.start();
    const double rate = HeadlessIterationsPerSecond(experiment, 200);
    const double elapsed = clock.elapsed() / 1000.0;
    QVERIFY(std::isfinite(rate) && rate > 0.0);
    // 200 steps took at least 200 / rate seconds of the call's wall time.
    QVERIFY2(200.0 / rate <= elapsed + 0.01, qPrintable(QString::number(rate)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, HeadlessIterationsPerSecond(experiment, 0));
    Experiment bad = experiment;
    bad.horizon = 0;
    QVERIFY_THROWS_EXCEPTION(ExperimentError, HeadlessIterationsPerSecond(bad, 10));
  }
};

}  // namespace bps::workbench

QTEST_GUILESS_MAIN(bps::workbench::RunControllerTest)
#include "run_controller_test.moc"
