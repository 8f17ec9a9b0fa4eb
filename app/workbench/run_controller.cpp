#include "run_controller.h"

#include <algorithm>
#include <exception>
#include <utility>

#include <QMetaObject>

namespace bps::workbench {

RunController::RunController(QObject* parent) : QObject(parent) {}

RunController::~RunController() {
  // Join before QObject's destructor: after this no report is posted, and QObject removes the
  // reports still queued for this object.
  EndWorker();
}

void RunController::EndWorker() {
  if (!worker_) return;
  worker_->RequestStop();
  worker_.reset();  // joins
}

RunWorkerEvents RunController::MakeEvents(std::uint64_t run) {
  // Each callback runs on the worker thread and only posts to this object's thread: a queued
  // call dies with its receiver, and `run` tells a late report from a stale run.
  RunWorkerEvents events;
  events.progress = [this, run](const RunProgress& progress) {
    QMetaObject::invokeMethod(
        this, [this, run, progress] { OnProgress(run, progress); }, Qt::QueuedConnection);
  };
  events.test_run = [this, run] {
    QMetaObject::invokeMethod(this, [this, run] { OnTestRun(run); }, Qt::QueuedConnection);
  };
  events.finished = [this, run] {
    QMetaObject::invokeMethod(
        this, [this, run] { OnEnded(run, State::kFinished, {}); }, Qt::QueuedConnection);
  };
  events.stopped = [this, run] {
    QMetaObject::invokeMethod(
        this, [this, run] { OnEnded(run, State::kStopped, {}); }, Qt::QueuedConnection);
  };
  events.failed = [this, run](const std::string& message) {
    const QString text = QString::fromStdString(message);
    QMetaObject::invokeMethod(
        this, [this, run, text] { OnEnded(run, State::kFailed, text); }, Qt::QueuedConnection);
  };
  return events;
}

bool RunController::Start(const Experiment& experiment, bool paused) {
  EndWorker();
  std::unique_ptr<const ExperimentModel> model;
  std::unique_ptr<ExperimentRunner> runner;
  try {
    model = std::make_unique<const ExperimentModel>(experiment);
    runner = ExperimentRunner::Make(*model);
  } catch (const std::exception& error) {  // ExperimentError, or an option the core refuses
    ++run_;
    Fail(QString::fromStdString(error.what()));
    return false;
  }
  return StartRunner(std::move(model), std::move(runner), paused);
}

bool RunController::StartRunner(std::unique_ptr<const ExperimentModel> model,
                                std::unique_ptr<ExperimentRunner> runner, bool paused) {
  EndWorker();
  ++run_;
  if (!model || !runner) {
    Fail(tr("no experiment to run"));
    return false;
  }
  last_error_.clear();
  const int total = runner->iterations_total();
  // PMMH records its initial state too: total + 1 rows at most.
  const int first_iteration =
      bps::DescribeAlgorithm(model->experiment()).evaluates_initial_state ? 0 : 1;
  // An adaptive run names its proposal scale among its columns; the GUI plots it.
  const std::vector<std::string> columns = runner->value_columns();
  const auto scale = std::find(columns.begin(), columns.end(), "scale");
  const int scale_column =
      scale == columns.end() ? -1 : static_cast<int>(scale - columns.begin());
  buffer_.Reset(runner->parameter_names(), runner->objective(), runner->acceptance() >= 0.0,
                first_iteration, total, total + 1, scale_column);
  last_progress_ = RunProgress{};
  last_progress_.total = total;
  worker_ = std::make_unique<RunWorker>(std::move(model), std::move(runner), &buffer_, options_,
                                        MakeEvents(run_));
  worker_->Start(paused);
  SetState(paused ? State::kPaused : State::kRunning);
  return true;
}

void RunController::Pause() {
  if (state_ != State::kRunning) return;
  worker_->Pause();
  SetState(State::kPaused);
}

void RunController::Resume() {
  if (state_ != State::kPaused) return;
  worker_->Resume();
  SetState(State::kRunning);
}

void RunController::Stop() {
  if (state_ != State::kRunning && state_ != State::kPaused) return;
  worker_->RequestStop();
  SetState(State::kStopped);
}

bool RunController::StepOnce() {
  if (state_ != State::kPaused) return false;
  worker_->StepOnce();
  return true;
}

void RunController::SetThrottle(double iterations_per_second) {
  options_.throttle = iterations_per_second > 0.0 ? iterations_per_second : 0.0;
  if (worker_) worker_->SetThrottle(options_.throttle);
}

void RunController::SetTestRunInterval(std::chrono::milliseconds interval) {
  options_.test_run_interval = interval;
  if (worker_) worker_->SetTestRunInterval(interval);
}

void RunController::SetState(State state) {
  if (state == state_) return;
  state_ = state;
  emit stateChanged(state);
}

void RunController::Fail(const QString& message) {
  last_error_ = message;
  SetState(State::kFailed);
  emit failed(message);
}

void RunController::OnProgress(std::uint64_t run, const RunProgress& progress) {
  if (run != run_) return;
  last_progress_ = progress;
  emit this->progress(progress.done, progress.total, progress.iterations_per_second,
                      progress.seconds_left);
}

void RunController::OnTestRun(std::uint64_t run) {
  if (run != run_) return;
  emit testRunUpdated();
}

void RunController::OnEnded(std::uint64_t run, State outcome, const QString& message) {
  if (run != run_) return;
  // The worker's last act was this report: joining takes no time.
  worker_.reset();
  switch (outcome) {
    case State::kFinished:
      SetState(State::kFinished);
      emit finished();
      break;
    case State::kFailed:
      Fail(message);
      break;
    default:
      SetState(State::kStopped);
      emit stopped();
      break;
  }
}

}  // namespace bps::workbench
