#pragma once
/// The comparison behind the Compare window (thesis figures 5.8 and 5.12, table 5.3): the
/// core's Comparison (compare/comparison.h), the same plan, seeds and test-run scores as
/// `bps compare`, stepped on its own thread. Results arrive as queued signals; Stop() ends it
/// between iterations.

#include <atomic>
#include <thread>
#include <vector>

#include <QObject>
#include <QString>

#include "compare/compare_plan.h"
#include "compare/comparison.h"
#include "experiment/experiment.h"

namespace bps::workbench {

/// One finished run of one entry of the comparison.
struct CompareRunResult {
  bps::CompareRun run;  ///< run.entry indexes CompareWorker::plan().entries
  /// The learning curve as a return R per iteration (bps::ReturnCurve), so that algorithms
  /// overlay; empty for adaptive PD, whose objective is a tracking error.
  std::vector<double> return_curve;
};

class CompareWorker : public QObject {
  Q_OBJECT

 public:
  explicit CompareWorker(QObject* parent = nullptr);
  ~CompareWorker() override;  ///< stops and joins

  /// Starts the comparison of `experiments` (validated here), `runs` each; `iterations` > 0
  /// overrides every experiment's iteration count. Returns false (and emits failed) if one is
  /// invalid or a comparison is already running.
  bool Start(const std::vector<bps::Experiment>& experiments, int runs, int iterations);
  void Stop();
  bool running() const { return running_.load(); }
  /// The plan of the last Start() (its entries in table 5.3's order); set before the thread
  /// starts and not changed while it runs, so the GUI thread may read it.
  const bps::ComparePlan& plan() const { return plan_; }

 signals:
  /// Overall progress: iterations done and planned over all runs.
  void progress(long long done, long long total);
  void runFinished(const bps::workbench::CompareRunResult& result);
  void finished(bool stopped);
  void failed(const QString& message);

 private:
  void Work(bps::ComparePlan plan);

  bps::ComparePlan plan_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};
};

}  // namespace bps::workbench

Q_DECLARE_METATYPE(bps::workbench::CompareRunResult)
