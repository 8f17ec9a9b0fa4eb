#pragma once
/// The comparison behind the Compare window (thesis figures 5.8 and 5.12, table 5.3): every
/// experiment of a group run `runs` times with seeds seed, seed + 1, ..., each run's point
/// estimate scored by the noise-free test run (metrics/test_run.h), as `bps compare` does.
/// Runs on its own thread; results arrive as queued signals; Stop() ends it between iterations.

#include <atomic>
#include <thread>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>

#include "experiment/experiment.h"
#include "metrics/test_run.h"

namespace bps::workbench {

/// One finished run of one experiment of the comparison.
struct CompareRunResult {
  int experiment_index = 0;  ///< into the list given to Start()
  int run = 0;               ///< 1-based
  /// The learning curve as a return R per iteration so that algorithms overlay: a gradient
  /// method's average batch return, PMMH's log J_hat / kappa (R itself for N = 1); empty for
  /// an algorithm whose objective is not a return (adaptive PD's tracking error).
  std::vector<double> curve;
  std::vector<double> point_estimate;
  bps::TestRunScore score;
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

 signals:
  /// Overall progress: iterations done and planned over all runs.
  void progress(long long done, long long total);
  void runFinished(const bps::workbench::CompareRunResult& result);
  void finished(bool stopped);
  void failed(const QString& message);

 private:
  void Work(std::vector<bps::Experiment> experiments, int runs);

  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};
};

}  // namespace bps::workbench

Q_DECLARE_METATYPE(bps::workbench::CompareRunResult)
