#include "experiment/run/chain_pool.h"

#include <stdexcept>

namespace bps {

ChainPool::ChainPool(int threads) {
  if (threads < 1) throw std::invalid_argument("ChainPool: threads must be >= 1");
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

ChainPool::~ChainPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ChainPool::Drain(std::unique_lock<std::mutex>& lock) {
  while (next_ < count_) {
    const int index = next_++;
    ++running_;
    lock.unlock();
    try {
      (*task_)(index);
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      lock.unlock();
    }
    lock.lock();
    --running_;
  }
  if (running_ == 0) batch_done_.notify_all();
}

void ChainPool::WorkerLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  std::size_t seen = batch_;
  while (true) {
    work_ready_.wait(lock, [&] { return stopping_ || batch_ != seen; });
    if (stopping_) return;
    seen = batch_;
    Drain(lock);
  }
}

void ChainPool::Run(int count, const std::function<void(int)>& task) {
  std::unique_lock<std::mutex> lock(mutex_);
  task_ = &task;
  count_ = count;
  next_ = 0;
  running_ = 0;
  error_ = nullptr;
  ++batch_;
  work_ready_.notify_all();
  Drain(lock);
  batch_done_.wait(lock, [&] { return next_ >= count_ && running_ == 0; });
  task_ = nullptr;
  count_ = 0;
  if (error_) {
    std::exception_ptr error = error_;
    error_ = nullptr;
    std::rethrow_exception(error);
  }
}

}  // namespace bps
