// A small persistent thread pool: the calling thread and size() - 1 workers share the parts of one job. The
// simd backend splits a population over it; the tracker, on one of its own, segments its two images, unmixes
// its spheres' edges and (wide search) breeds and decodes its genes.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dualeye {

class WorkerPool {
 public:
  // threads: total threads including the caller; 0: one per hardware thread.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls part(i) once for every i in [0, parts), spread over the threads; returns when all have returned.
  // A part's exception is rethrown here, the first one once the parts already running have returned. Not
  // reentrant: one job at a time.
  void run(std::size_t parts, const std::function<void(std::size_t)>& part);
  // Calls range(begin, end) over [0, n) in consecutive ranges, kRangesPerThread a thread, each a multiple of
  // `granularity` long but the last; one call range(0, n) on the calling thread when n < min_parallel (waking
  // the workers would cost more than it saves) or the pool has no workers.
  void run_ranges(std::size_t n, std::size_t min_parallel, std::size_t granularity,
                  const std::function<void(std::size_t begin, std::size_t end)>& range);
  // So that a thread slowed by the other tenants of the machine does not hold up the job.
  static constexpr std::size_t kRangesPerThread = 4;

 private:
  void worker_loop();
  void take_parts();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t parts_ = 0, next_ = 0;
  // Written under the lock, and also read without it by a thread polling before it sleeps (worker_pool.cpp).
  std::atomic<std::size_t> finished_ = 0, generation_ = 0;
  std::exception_ptr failure_;  // the job's first exception
  bool stop_ = false;
};

// WorkerPool::run and run_ranges where the pool is optional: null runs the same calls on the calling thread.
void run_parts(WorkerPool* pool, std::size_t parts, const std::function<void(std::size_t)>& part);
void run_ranges(WorkerPool* pool, std::size_t n, std::size_t min_parallel, std::size_t granularity,
                const std::function<void(std::size_t begin, std::size_t end)>& range);

}  // namespace dualeye
