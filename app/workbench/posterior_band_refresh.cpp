#include "posterior_band_refresh.h"

#include <exception>
#include <utility>

#include <QThread>

namespace bps::workbench {

PosteriorBandRefresh::PosteriorBandRefresh(QObject* parent) : QObject(parent) {}

PosteriorBandRefresh::~PosteriorBandRefresh() {
  if (thread_ != nullptr) {
    thread_->wait();
    delete thread_;
  }
}

void PosteriorBandRefresh::Request(const bps::Experiment& experiment,
                                   std::vector<Eigen::VectorXd> thetas) {
  pending_ = Job{experiment, std::move(thetas)};
  StartPending();
}

void PosteriorBandRefresh::Cancel() {
  pending_.reset();
  ++generation_;
}

void PosteriorBandRefresh::StartPending() {
  if (!pending_ || thread_ != nullptr) return;
  auto job = std::make_shared<Job>(std::move(*pending_));
  pending_.reset();
  result_ = std::make_shared<Result>();
  running_generation_ = generation_;
  thread_ = QThread::create([job, result = result_] {
    try {
      const bps::ExperimentModel model(job->experiment);
      result->band = ComputePosteriorBand(model, job->thetas);
    } catch (const std::exception& error) {
      result->error = error.what();
    }
  });
  const std::uint64_t serial = ++thread_serial_;
  connect(thread_, &QThread::finished, this, [this, serial] {
    if (serial == thread_serial_) Finished();
  });
  thread_->start(QThread::LowPriority);
}

void PosteriorBandRefresh::Finished() {
  if (thread_ == nullptr) return;
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
  const std::shared_ptr<Result> result = std::move(result_);
  if (running_generation_ == generation_ && result) {
    if (result->error.empty()) {
      emit Ready(result->band);
    } else {
      emit Failed(QString::fromStdString(result->error));
    }
  }
  StartPending();
}

void PosteriorBandRefresh::WaitForIdle() {
  while (busy()) {
    StartPending();
    if (thread_ != nullptr) {
      thread_->wait();
      Finished();
    }
  }
}

}  // namespace bps::workbench
