#pragma once
/// The loop that runs an experiment on its own thread: ExperimentRunner::Step() until done,
/// each record appended to a RunBuffer, an atomic stop flag checked between steps, a condition
/// variable to wait on while paused, an optional throttle, and a noise-free test run of the
/// point estimate every few seconds. It never touches widgets: it reports through callbacks
/// called on its own thread (RunController turns them into queued signals).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "run_buffer.h"
#include "test_run_simulation.h"

namespace bps::workbench {

/// What the progress line shows.
struct RunProgress {
  int done = 0;   ///< iterations done (PMMH's initial state does not count)
  int total = 0;  ///< iterations planned
  double iterations_per_second = 0.0;  ///< over the last second of running; 0 if unknown
  double seconds_left = -1.0;          ///< at that rate; -1 while the rate is unknown
};

/// Called on the worker's thread; each may be empty. Exactly one of finished, stopped and
/// failed is called, last.
struct RunWorkerEvents {
  std::function<void(const RunProgress&)> progress;  ///< at most every progress_interval
  std::function<void()> test_run;                    ///< a new test run is in the buffer
  std::function<void()> finished;                    ///< every iteration done
  std::function<void()> stopped;                     ///< RequestStop() ended the run early
  std::function<void(const std::string&)> failed;    ///< an exception; what() is the text
};

struct RunWorkerOptions {
  /// Wall time between test runs; one also runs at the start and at the end.
  std::chrono::milliseconds test_run_interval{2000};
  std::uint64_t test_run_seed = kTestRunSeed;
  /// Wall time between progress reports (10 Hz); one also follows every StepOnce and the end.
  std::chrono::milliseconds progress_interval{100};
  double throttle = 0.0;  ///< iterations per second; 0 = full speed
};

class RunWorker {
 public:
  /// Takes the model and its runner (the runner refers to the model); `buffer` must outlive
  /// the worker and have been Reset() for this run.
  RunWorker(std::unique_ptr<const ExperimentModel> model,
            std::unique_ptr<ExperimentRunner> runner, RunBuffer* buffer,
            RunWorkerOptions options, RunWorkerEvents events);
  /// Stops the loop and joins the thread (waits for the current step at most).
  ~RunWorker();
  RunWorker(const RunWorker&) = delete;
  RunWorker& operator=(const RunWorker&) = delete;

  /// Starts the thread: Initialize() (PMMH evaluates iteration 0), then steps; with `paused`
  /// it waits after Initialize() for Resume() or StepOnce(). Call once.
  void Start(bool paused);
  /// Takes effect between steps: the step in progress completes first.
  void Pause();
  void Resume();
  /// One more iteration while paused (ignored when running); requests add up.
  void StepOnce();
  /// Ends the loop after the current step; stopped (or finished) follows.
  void RequestStop();
  /// Iterations per second, 0 = full speed; takes effect at once, even mid-wait.
  void SetThrottle(double iterations_per_second);
  void SetTestRunInterval(std::chrono::milliseconds interval);
  /// Waits for the thread to end (after finished/stopped/failed). Safe to call twice.
  void Join();

 private:
  void Loop();
  void RunSteps();
  // Waits until a step may be taken; false when the loop must end.
  bool WaitForTurn(std::chrono::steady_clock::time_point last_step);
  void RunTestRun();
  void ReportProgress();

  std::unique_ptr<const ExperimentModel> model_;
  std::unique_ptr<ExperimentRunner> runner_;  // destroyed before model_, which it refers to
  RunBuffer* buffer_;
  RunWorkerOptions options_;
  RunWorkerEvents events_;

  std::atomic<bool> stop_{false};
  std::mutex mutex_;  // guards paused_, steps_requested_, throttle_, test_run_interval_
  std::condition_variable wake_;
  bool paused_ = false;
  int steps_requested_ = 0;
  double throttle_ = 0.0;
  std::chrono::milliseconds test_run_interval_;
  std::thread thread_;
};

}  // namespace bps::workbench
