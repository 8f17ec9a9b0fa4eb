#pragma once
/// The one object that owns the GUI's run (no global: STYLE.md, "The Qt side"). It lives in
/// the GUI thread, builds the run from an Experiment, runs it on a RunWorker thread and turns
/// the worker's reports into signals. Its RunBuffer is what the plots read on their timer.
///
/// States: Idle -> Start -> Running <-> Paused (Pause/Resume; StepOnce while paused) ->
/// Finished (every iteration done) | Stopped (Stop) | Failed (a bad experiment or an error in
/// the run). From Finished, Stopped or Failed, Start begins a new run. Destroying the
/// controller mid-run stops and joins the worker.

#include <chrono>
#include <cstdint>
#include <memory>

#include <QObject>
#include <QString>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "run_buffer.h"
#include "run_worker.h"

namespace bps::workbench {

class RunController : public QObject {
  Q_OBJECT

 public:
  enum class State { kIdle, kRunning, kPaused, kFinished, kStopped, kFailed };
  Q_ENUM(State)

  explicit RunController(QObject* parent = nullptr);
  /// Stops the run, if any, and joins its thread (waits for the step in progress).
  ~RunController() override;

  /// Validates `experiment` and starts it on the worker thread (Running, or Paused right after
  /// Initialize() with `paused`, ready for StepOnce). A bad experiment emits failed() with
  /// the ExperimentError's message (e.g. "algorithm.proposal_cov: ...") and returns false. A
  /// run still active is stopped first (this waits for its current step).
  bool Start(const Experiment& experiment, bool paused = false);
  /// Starts a run of an already-built runner of `model` (the tests' fakes; callers with their
  /// own runner). The runner must refer to `model`.
  bool StartRunner(std::unique_ptr<const ExperimentModel> model,
                   std::unique_ptr<ExperimentRunner> runner, bool paused = false);
  /// Running -> Paused; ignored otherwise. The step in progress completes and is recorded.
  void Pause();
  /// Paused -> Running; ignored otherwise.
  void Resume();
  /// Running or Paused -> Stopped at once; the worker ends after its current step, then
  /// stopped() is emitted. Ignored otherwise.
  void Stop();
  /// One iteration while Paused (for teaching); false (and nothing happens) in other states.
  bool StepOnce();
  /// Iterations per second for demonstrations; 0 (or less) = full speed. Applies to the run
  /// in progress at once and to later runs.
  void SetThrottle(double iterations_per_second);
  double throttle() const { return options_.throttle; }
  /// Wall time between test runs (default 2 s); applies at once and to later runs.
  void SetTestRunInterval(std::chrono::milliseconds interval);

  State state() const { return state_; }
  /// The current (or last) run's data; safe to read from the GUI thread at any time.
  const RunBuffer& buffer() const { return buffer_; }
  /// The last progress report.
  const RunProgress& last_progress() const { return last_progress_; }
  /// The message of the last failure, empty if none.
  const QString& last_error() const { return last_error_; }

 signals:
  void stateChanged(bps::workbench::RunController::State state);
  /// At most about 10 times a second while running, after each StepOnce and at the end.
  /// seconds_left is -1 while the rate is unknown.
  void progress(int done, int total, double iterations_per_second, double seconds_left);
  /// A new test run is in buffer() (every test-run interval, and at the start and the end).
  void testRunUpdated();
  /// Every iteration is done (state Finished).
  void finished();
  /// The worker has ended after Stop() (state Stopped).
  void stopped();
  /// The experiment was bad or the run threw (state Failed); `message` says what.
  void failed(const QString& message);

 private:
  void SetState(State state);
  void Fail(const QString& message);
  void EndWorker();
  RunWorkerEvents MakeEvents(std::uint64_t run);
  // Slots for the worker's reports, run in the GUI thread; stale runs are ignored.
  void OnProgress(std::uint64_t run, const RunProgress& progress);
  void OnTestRun(std::uint64_t run);
  void OnEnded(std::uint64_t run, State outcome, const QString& message);

  RunBuffer buffer_;
  RunWorkerOptions options_;
  std::unique_ptr<RunWorker> worker_;
  std::uint64_t run_ = 0;  // which run the worker's reports belong to
  State state_ = State::kIdle;
  RunProgress last_progress_;
  QString last_error_;
};

}  // namespace bps::workbench
