#pragma once
/// The worker behind the Figures window and `bps-workbench --figure` (issue 14): one thesis
/// figure's FigureRun (core/figures/figure_run.h: the same plan, seeds and test runs as `bps
/// compare`) stepped on its own thread, then built into a FigureData there. Progress and the
/// finished figure arrive as queued signals; Stop() ends it between iterations.

#include <atomic>
#include <memory>
#include <thread>

#include <QObject>
#include <QString>

#include "figures/figure_catalog.h"
#include "figures/figure_data.h"
#include "figures/figure_run.h"

namespace bps::workbench {

class FigureWorker : public QObject {
  Q_OBJECT

 public:
  explicit FigureWorker(QObject* parent = nullptr);
  ~FigureWorker() override;  ///< stops and joins

  /// Plans `spec` with `options` (here, on the caller's thread, so that a bad option fails at
  /// once) and starts stepping it. Returns false (and emits failed with the reason) if the
  /// plan is refused or a figure is already being made.
  bool Start(const bps::FigureSpec& spec, const bps::FigureOptions& options);
  /// Ends the run between two iterations; `finished` is then not emitted, `stopped` is.
  void Stop();
  bool running() const { return running_.load(); }
  /// Rollouts the started figure plans over all its runs (the thesis' measure of load).
  long long rollouts_planned() const { return rollouts_planned_; }

 signals:
  /// `fraction` of the rollouts done, in [0, 1]; at most every ~50 ms and once at the end.
  void progress(double fraction, long long rollouts_done, long long rollouts_planned);
  void finished(const bps::FigureData& figure);
  void stopped();
  /// The run or the building of the figure threw; the worker is idle again.
  void failed(const QString& message);

 private:
  void Work(std::unique_ptr<bps::FigureRun> run);

  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};
  long long rollouts_planned_ = 0;
};

}  // namespace bps::workbench

Q_DECLARE_METATYPE(bps::FigureData)
