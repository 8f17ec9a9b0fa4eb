#include "compare_worker.h"

#include <exception>
#include <memory>

#include <QMetaObject>

#include "experiment/run/experiment_runner.h"

namespace bps::workbench {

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
  std::vector<bps::Experiment> plan = experiments;
  for (bps::Experiment& experiment : plan) {
    if (iterations > 0) experiment.algorithm.set_iterations(iterations);
    try {
      bps::ValidateExperiment(experiment);
    } catch (const bps::ExperimentError& error) {
      emit failed(tr("%1: %2").arg(QString::fromStdString(experiment.name),
                                   QString::fromStdString(error.what())));
      return false;
    }
  }
  if (thread_.joinable()) thread_.join();
  stop_ = false;
  running_ = true;
  thread_ = std::thread(&CompareWorker::Work, this, std::move(plan), runs);
  return true;
}

void CompareWorker::Stop() { stop_ = true; }

void CompareWorker::Work(std::vector<bps::Experiment> experiments, int runs) {
  long long total = 0;
  for (const bps::Experiment& experiment : experiments) total += 1LL * experiment.algorithm.iterations() * runs;
  long long done = 0;
  // Signals cross to the GUI thread queued (this object lives there).
  try {
    for (int index = 0; index < static_cast<int>(experiments.size()) && !stop_; ++index) {
      for (int run = 1; run <= runs && !stop_; ++run) {
        bps::Experiment experiment = experiments[index];
        experiment.seed = experiments[index].seed + static_cast<std::uint64_t>(run - 1);
        const bps::ExperimentModel model(experiment);
        std::unique_ptr<bps::ExperimentRunner> runner = bps::ExperimentRunner::Make(model);
        runner->Initialize();
        const int planned = runner->iterations_total();
        while (!runner->done() && !stop_) {
          runner->Step();
          ++done;
          if (done % 64 == 0) emit progress(done, total);
        }
        if (stop_) break;
        // Adaptive PD may stop before its planned count: keep the bar honest.
        total -= planned - runner->iterations_done();
        CompareRunResult result;
        result.experiment_index = index;
        result.run = run;
        // Only returns overlay: adaptive PD's objective (a tracking error) has no curve here.
        const std::string objective = runner->objective_name();
        const bool is_log_j = objective == "log_J_hat";
        if (is_log_j || objective == "average_return") {
          for (const bps::IterationRecord& record : runner->records()) {
            result.curve.push_back(is_log_j ? record.objective / experiment.kappa
                                            : record.objective);
          }
        }
        const Eigen::VectorXd estimate = runner->PointEstimate();
        result.point_estimate.assign(estimate.data(), estimate.data() + estimate.size());
        result.score = bps::ScoreTestRun(model, estimate);
        emit runFinished(result);
        emit progress(done, total);
      }
    }
  } catch (const std::exception& error) {
    emit failed(QString::fromStdString(error.what()));
  }
  const bool stopped = stop_.load();
  running_ = false;
  emit finished(stopped);
}

}  // namespace bps::workbench
