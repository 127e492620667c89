// A small persistent thread pool: the calling thread and size() - 1 workers share the parts of one job.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dualeye::simd {

class WorkerPool {
 public:
  // threads: total threads including the caller; 0: one per hardware thread.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls part(i) once for every i in [0, parts), spread over the threads; returns when all have returned.
  // part must not throw. Not reentrant: one job at a time.
  void run(std::size_t parts, const std::function<void(std::size_t)>& part);

 private:
  void worker_loop();
  void take_parts();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t parts_ = 0, next_ = 0, finished_ = 0;
  std::size_t generation_ = 0;
  bool stop_ = false;
};

}  // namespace dualeye::simd
