#pragma once
// A fixed set of threads that run a job over indices 0..n-1 together with the caller, one
// index at a time, and sleep between jobs: a vector environment's step is about a
// millisecond, too short to start threads for each one.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace testbed::python {

class WorkerPool {
 public:
  // `threads` in all, the caller's included.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Calls job(i) once for every i in [0, n), on the pool's threads and the caller's;
  // returns when all calls have. job must not throw.
  void run(std::size_t n, const std::function<void(std::size_t)>& job);

 private:
  void work();
  void serve();

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<std::size_t> next_{0};
  std::size_t round_ = 0, busy_ = 0;
  bool stop_ = false;
};

}  // namespace testbed::python
