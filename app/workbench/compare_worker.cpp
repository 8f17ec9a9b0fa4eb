#include "compare_worker.h"

#include <exception>
#include <stdexcept>
#include <utility>

#include <QMetaObject>

namespace bps::workbench {

namespace {

// Progress signals every this many iterations (a 50,000-iteration run would otherwise flood
// the GUI thread's queue).
constexpr long long kProgressEvery = 64;

}  // namespace

CompareWorker::CompareWorker(QObject* parent) : QObject(parent) {
  qRegisterMetaType<bps::workbench::CompareRunResult>();
}

CompareWorker::~CompareWorker() {
  Stop();
  if (thread_.joinable()) thread_.join();
}

bool CompareWorker::Start(const std::vector<bps::Experiment>& experiments, int runs,
                          int iterations) {
  if (running_.load()) {
    emit failed(tr("A comparison is already running."));
    return false;
  }
  if (experiments.empty() || runs < 1) {
    emit failed(tr("Choose at least one experiment and one run."));
    return false;
  }
  bps::CompareOptions options;
  options.runs = runs;
  if (iterations > 0) options.iterations = iterations;
  // Each experiment checked on its own first, so that the message names it.
  for (bps::Experiment experiment : experiments) {
    if (iterations > 0) experiment.algorithm.set_iterations(iterations);
    try {
      bps::ValidateExperiment(experiment);
    } catch (const bps::ExperimentError& error) {
      emit failed(tr("%1: %2").arg(QString::fromStdString(experiment.name),
                                   QString::fromStdString(error.what())));
      return false;
    }
  }
  try {
    plan_ = bps::MakeComparePlan(experiments, options);
  } catch (const std::exception& error) {
    emit failed(QString::fromStdString(error.what()));
    return false;
  }
  if (thread_.joinable()) thread_.join();
  stop_ = false;
  running_ = true;
  thread_ = std::thread(&CompareWorker::Work, this, plan_);
  return true;
}

void CompareWorker::Stop() { stop_ = true; }

void CompareWorker::Work(bps::ComparePlan plan) {
  // Signals cross to the GUI thread queued (this object lives there).
  try {
    bps::Comparison comparison(std::move(plan));
    long long steps = 0;
    while (!comparison.done() && !stop_) {
      const bool run_finished = comparison.Step();
      if (++steps % kProgressEvery == 0) {
        emit progress(comparison.iterations_done(), comparison.iterations_planned());
      }
      if (!run_finished) continue;
      CompareRunResult result;
      result.run = comparison.finished_runs().back();
      result.return_curve = bps::ReturnCurve(result.run, comparison.current_experiment().kappa);
      emit runFinished(result);
      emit progress(comparison.iterations_done(), comparison.iterations_planned());
    }
  } catch (const std::exception& error) {
    emit failed(QString::fromStdString(error.what()));
  }
  const bool stopped = stop_.load();
  running_ = false;
  emit finished(stopped);
}

}  // namespace bps::workbench
