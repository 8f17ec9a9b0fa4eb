#pragma once
/// A small fixed pool of std::threads that runs one batch of independent tasks at a time: what
/// PmmhRunner steps its chains with. Run(count, task) calls task(0) .. task(count - 1), each
/// exactly once, spread over the workers and the calling thread, and returns when all are done.
/// Which thread runs which task is not fixed, so a task must depend on its index only (each
/// chain owns its generator, so the chains' numbers do not depend on the thread count).

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bps {

class ChainPool {
 public:
  /// `threads` >= 1 threads in all, the caller's included: threads - 1 workers are started.
  explicit ChainPool(int threads);
  /// Joins the workers (they finish no task: Run() has returned before).
  ~ChainPool();
  ChainPool(const ChainPool&) = delete;
  ChainPool& operator=(const ChainPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Runs task(i) for i in [0, count); rethrows the first exception a task threw (after every
  /// task has ended). Not reentrant: one Run() at a time, from one thread.
  void Run(int count, const std::function<void(int)>& task);

 private:
  void WorkerLoop();
  // Takes and runs tasks of the current batch until none is left.
  void Drain(std::unique_lock<std::mutex>& lock);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable batch_done_;
  const std::function<void(int)>* task_ = nullptr;
  int count_ = 0;
  int next_ = 0;         // the next task index to hand out
  int running_ = 0;      // tasks handed out and not yet finished
  std::size_t batch_ = 0;  // increments per Run(), so a worker sees each batch once
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace bps
