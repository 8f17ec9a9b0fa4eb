#include "run_worker.h"

#include <exception>
#include <utility>

#include "iteration_rate.h"

namespace bps::workbench {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

RunWorker::RunWorker(std::unique_ptr<const ExperimentModel> model,
                     std::unique_ptr<ExperimentRunner> runner, RunBuffer* buffer,
                     RunWorkerOptions options, RunWorkerEvents events)
    : model_(std::move(model)),
      runner_(std::move(runner)),
      buffer_(buffer),
      options_(options),
      events_(std::move(events)),
      throttle_(options.throttle),
      test_run_interval_(options.test_run_interval) {}

RunWorker::~RunWorker() {
  RequestStop();
  Join();
}

void RunWorker::Start(bool paused) {
  {
    std::lock_guard lock(mutex_);
    paused_ = paused;
  }
  thread_ = std::thread([this] { Loop(); });
}

void RunWorker::Pause() {
  std::lock_guard lock(mutex_);
  paused_ = true;
  steps_requested_ = 0;
}

void RunWorker::Resume() {
  {
    std::lock_guard lock(mutex_);
    paused_ = false;
    steps_requested_ = 0;
  }
  wake_.notify_all();
}

void RunWorker::StepOnce() {
  {
    std::lock_guard lock(mutex_);
    if (!paused_) return;
    ++steps_requested_;
  }
  wake_.notify_all();
}

void RunWorker::RequestStop() {
  {
    // Under the mutex, so that a waiter cannot miss the flag between its check and its wait.
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
}

void RunWorker::SetThrottle(double iterations_per_second) {
  {
    std::lock_guard lock(mutex_);
    throttle_ = iterations_per_second > 0.0 ? iterations_per_second : 0.0;
  }
  wake_.notify_all();
}

void RunWorker::SetTestRunInterval(std::chrono::milliseconds interval) {
  std::lock_guard lock(mutex_);
  test_run_interval_ = interval;
}

void RunWorker::Join() {
  if (thread_.joinable()) thread_.join();
}

void RunWorker::Loop() {
  try {
    RunSteps();
  } catch (const std::exception& error) {
    if (events_.failed) events_.failed(error.what());
    return;
  } catch (...) {
    if (events_.failed) events_.failed("unknown error in the run");
    return;
  }
  if (runner_->done()) {
    if (events_.finished) events_.finished();
  } else if (events_.stopped) {
    events_.stopped();
  }
}

bool RunWorker::WaitForTurn(Clock::time_point last_step) {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (stop_) return false;
    if (paused_) {
      if (steps_requested_ > 0) {
        --steps_requested_;
        return true;
      }
      wake_.wait(lock);
      continue;
    }
    if (throttle_ <= 0.0) return true;
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / throttle_));
    const Clock::time_point due = last_step + period;
    if (Clock::now() >= due) return true;
    // Woken early by stop, pause or a new throttle: the loop re-reads them all.
    wake_.wait_until(lock, due);
  }
}

void RunWorker::RunSteps() {
  runner_->Initialize();
  for (const IterationRecord& record : runner_->records()) buffer_->Append(record);
  RunTestRun();
  ReportProgress();

  IterationRate rate;
  Clock::time_point last_step = Clock::now() - std::chrono::hours(1);
  Clock::time_point last_test_run = Clock::now();
  Clock::time_point last_progress = Clock::now();
  bool was_paused = false;
  RunProgress progress;
  progress.total = runner_->iterations_total();
  while (!runner_->done()) {
    if (!WaitForTurn(last_step)) break;
    bool paused;
    std::chrono::milliseconds test_run_interval;
    {
      std::lock_guard lock(mutex_);
      paused = paused_;
      test_run_interval = test_run_interval_;
    }
    // Idle time while paused must not count in the rate, nor single steps taken then.
    if (paused != was_paused) rate.Restart();
    was_paused = paused;

    last_step = Clock::now();
    buffer_->Append(runner_->Step());
    const Clock::time_point now = Clock::now();
    if (!paused) rate.Add(now, runner_->iterations_done());

    if (now - last_test_run >= test_run_interval) {
      RunTestRun();
      last_test_run = Clock::now();
    }
    if (paused || now - last_progress >= options_.progress_interval) {
      progress.done = runner_->iterations_done();
      progress.iterations_per_second = rate.per_second();
      progress.seconds_left = progress.iterations_per_second > 0.0
                                  ? (progress.total - progress.done) /
                                        progress.iterations_per_second
                                  : -1.0;
      if (events_.progress) events_.progress(progress);
      last_progress = now;
    }
  }
  RunTestRun();  // the final answer's behaviour, whether finished or stopped (one episode)
  progress.done = runner_->iterations_done();
  progress.iterations_per_second = rate.per_second();
  progress.seconds_left = runner_->done() ? 0.0 : -1.0;
  // A run that stops before its planned count (tempered SMC at final_beta before its stage
  // limit, adaptive PD when it has converged) is complete: the bar says so.
  if (runner_->done()) progress.total = progress.done;
  if (events_.progress) events_.progress(progress);
}

void RunWorker::RunTestRun() {
  TestRun test_run;
  test_run.theta = runner_->PointEstimate();
  test_run.iteration = runner_->records().empty() ? 0 : runner_->records().back().iteration;
  test_run.trajectory = SimulateTestRun(*model_, test_run.theta, options_.test_run_seed);
  buffer_->SetTestRun(std::move(test_run));
  if (events_.test_run) events_.test_run();
}

void RunWorker::ReportProgress() {
  RunProgress progress;
  progress.done = runner_->iterations_done();
  progress.total = runner_->iterations_total();
  if (events_.progress) events_.progress(progress);
}

}  // namespace bps::workbench
