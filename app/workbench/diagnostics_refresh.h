#pragma once
/// Keeps the diagnostics of a live run fresh without holding up the GUI thread: each Request
/// hands a copy of the rows to a thread of its own (QThread::create), at most one at a time and
/// at most one start per interval (1 s by default); a request that arrives meanwhile waits as
/// the one pending (a newer replaces it), so the table follows the run about once a second
/// whatever the refresh rate. Ready is emitted on the GUI thread.
///
/// Measured (this machine, 2 shared cores): 50,000 iterations x 30 parameters after a 75 %
/// burn-in take about the figure the status line prints (RunDiagnostics::seconds).

#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include "run_buffer.h"
#include "run_diagnostics.h"

class QThread;

namespace bps::workbench {

class DiagnosticsRefresh : public QObject {
  Q_OBJECT

 public:
  explicit DiagnosticsRefresh(QObject* parent = nullptr);
  /// Waits for a computation still running (its result is dropped).
  ~DiagnosticsRefresh() override;

  /// The diagnostics of `rows` (copied here: theta, chain and iteration) after
  /// `burn_in_percent` of each chain's rows. Returns at once.
  void Request(const RunRows& rows, int burn_in_percent);
  /// Forgets the pending request and drops the result of a running one (a new run begins).
  void Cancel();
  /// The least time between two starts, ms (1000 by default; tests use 0).
  void SetInterval(int milliseconds);
  /// A computation running or waiting for its start.
  bool busy() const { return thread_ != nullptr || pending_.has_value(); }
  /// Blocks until nothing is running or pending (export, tests); emits Ready for it first.
  void WaitForIdle();

 signals:
  void Ready(const bps::workbench::RunDiagnostics& diagnostics);

 private:
  struct Job {
    RunRows rows;
    int burn_in_percent = 0;
  };
  void StartPending();
  void Finished();

  std::optional<Job> pending_;
  QThread* thread_ = nullptr;
  std::shared_ptr<RunDiagnostics> result_;
  std::uint64_t generation_ = 0;  // Cancel increments: a result of an older one is dropped
  std::uint64_t running_generation_ = 0;
  std::uint64_t thread_serial_ = 0;  // of the thread running (or last run)
  QElapsedTimer since_start_;
  QTimer delay_;
  int interval_ms_ = 1000;
};

}  // namespace bps::workbench
