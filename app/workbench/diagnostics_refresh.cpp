#include "diagnostics_refresh.h"

#include <utility>

#include <QCoreApplication>
#include <QThread>

namespace bps::workbench {

DiagnosticsRefresh::DiagnosticsRefresh(QObject* parent) : QObject(parent) {
  delay_.setSingleShot(true);
  connect(&delay_, &QTimer::timeout, this, &DiagnosticsRefresh::StartPending);
}

DiagnosticsRefresh::~DiagnosticsRefresh() {
  if (thread_ != nullptr) {
    thread_->wait();
    delete thread_;
  }
}

void DiagnosticsRefresh::SetInterval(int milliseconds) { interval_ms_ = std::max(milliseconds, 0); }

void DiagnosticsRefresh::Request(const RunRows& rows, int burn_in_percent) {
  Job job;
  job.burn_in_percent = burn_in_percent;
  job.rows.first_row = rows.first_row;
  job.rows.iteration = rows.iteration;
  job.rows.chain = rows.chain;
  job.rows.theta = rows.theta;
  pending_ = std::move(job);
  StartPending();
}

void DiagnosticsRefresh::Cancel() {
  pending_.reset();
  delay_.stop();
  ++generation_;
}

void DiagnosticsRefresh::StartPending() {
  if (!pending_ || thread_ != nullptr) return;  // Finished starts it
  if (since_start_.isValid() && since_start_.elapsed() < interval_ms_) {
    if (!delay_.isActive()) delay_.start(static_cast<int>(interval_ms_ - since_start_.elapsed()));
    return;
  }
  auto job = std::make_shared<Job>(std::move(*pending_));
  pending_.reset();
  result_ = std::make_shared<RunDiagnostics>();
  running_generation_ = generation_;
  since_start_.start();
  thread_ = QThread::create([job, result = result_] {
    const ChainColumns chains = SplitChains(job->rows);
    *result = ComputeRunDiagnostics(chains, BurnInIteration(chains, job->burn_in_percent));
  });
  const std::uint64_t serial = ++thread_serial_;
  // WaitForIdle may have finished this thread already: then its queued signal is stale.
  connect(thread_, &QThread::finished, this, [this, serial] {
    if (serial == thread_serial_) Finished();
  });
  thread_->start(QThread::LowPriority);
}

void DiagnosticsRefresh::Finished() {
  if (thread_ == nullptr) return;
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
  const std::shared_ptr<RunDiagnostics> result = std::move(result_);
  if (running_generation_ == generation_ && result) emit Ready(*result);
  StartPending();
}

void DiagnosticsRefresh::WaitForIdle() {
  while (thread_ != nullptr || pending_) {
    if (thread_ == nullptr) {
      since_start_.invalidate();  // no waiting for the interval now
      StartPending();
    }
    if (thread_ != nullptr) {
      thread_->wait();
      Finished();
    }
  }
}

}  // namespace bps::workbench
