#include "engine/parallel/worker_pool.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

namespace dualeye {
namespace {

// How long a thread that has run out of work polls for the next job (a worker) or for the last parts to finish
// (the caller) before it sleeps on the condition variable. Waking a sleeping thread takes tens of microseconds
// on a virtual machine, about a tenth of a 1,024-gene evaluation on two threads, and the population's calls and
// a frame's stages come back to back; past this the thread stops taking a core from other work.
constexpr auto kSpin = std::chrono::microseconds(50);

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// Polls ready() until it holds or kSpin has passed; the caller then takes the lock and checks again. Each round
// yields the core, so that where more threads than cores are runnable (`dualeye dock --threads N`) the poll
// does not hold one from them.
template <class Ready>
void spin_until(Ready ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  while (!ready() && std::chrono::steady_clock::now() <= until) {
    for (int i = 0; i < 64; ++i) cpu_relax();
    std::this_thread::yield();
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads) {
  const int total = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < total; ++i) workers_.emplace_back([this] { worker_loop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

// Parts are handed out one at a time under the lock: jobs are a handful of large parts, so contention is nil.
void WorkerPool::take_parts() {
  std::unique_lock lock(mutex_);
  while (next_ < parts_) {
    const std::size_t i = next_++;
    const auto* job = job_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      (*job)(i);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (failure && !failure_) failure_ = failure;
    if (++finished_ == parts_) done_.notify_all();
  }
}

void WorkerPool::worker_loop() {
  std::size_t seen = 0;
  for (;;) {
    spin_until([&] { return generation_.load(std::memory_order_acquire) != seen; });
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    take_parts();
  }
}

void WorkerPool::run(std::size_t parts, const std::function<void(std::size_t)>& part) {
  if (workers_.empty() || parts <= 1) {
    for (std::size_t i = 0; i < parts; ++i) part(i);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    job_ = &part;
    parts_ = parts;
    next_ = 0;
    finished_ = 0;
    failure_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  take_parts();
  spin_until([&] { return finished_.load(std::memory_order_acquire) == parts_; });
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return finished_ == parts_; });
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

void WorkerPool::run_ranges(std::size_t n, std::size_t min_parallel, std::size_t granularity,
                            const std::function<void(std::size_t, std::size_t)>& range) {
  if (n < min_parallel || workers_.empty()) {
    if (n > 0) range(0, n);
    return;
  }
  const std::size_t parts = static_cast<std::size_t>(size()) * kRangesPerThread;
  const std::size_t step = std::max<std::size_t>(granularity, 1);
  const std::size_t chunk = ((n + parts - 1) / parts + step - 1) / step * step;
  run((n + chunk - 1) / chunk, [&](std::size_t part) {
    const std::size_t begin = part * chunk;
    range(begin, std::min(n, begin + chunk));
  });
}

void run_parts(WorkerPool* pool, std::size_t parts, const std::function<void(std::size_t)>& part) {
  if (pool) return pool->run(parts, part);
  for (std::size_t i = 0; i < parts; ++i) part(i);
}

void run_ranges(WorkerPool* pool, std::size_t n, std::size_t min_parallel, std::size_t granularity,
                const std::function<void(std::size_t, std::size_t)>& range) {
  if (pool) return pool->run_ranges(n, min_parallel, granularity, range);
  if (n > 0) range(0, n);
}

}  // namespace dualeye
