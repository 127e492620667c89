// The worker pool behind the simd backend's parts and the tracker's per-frame stages: every part runs exactly
// once, on more than one thread when it has workers, whether the workers were still polling for the job or had
// gone to sleep, and a part's exception reaches the caller.
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "engine/parallel/worker_pool.hpp"

namespace dualeye {
namespace {

TEST(WorkerPool, EveryPartRunsOnceAcrossTheThreads) {
  for (int threads : {1, 2, 4}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (std::size_t parts : {0u, 1u, 2u, 7u, 1000u}) {
      std::vector<std::atomic<int>> calls(parts);
      std::mutex mutex;
      std::set<std::thread::id> ids;
      pool.run(parts, [&](std::size_t i) {
        ++calls[i];
        // Slow enough that a waiting worker takes some parts before the caller has done them all.
        std::this_thread::sleep_for(std::chrono::microseconds(50));
        std::lock_guard lock(mutex);
        ids.insert(std::this_thread::get_id());
      });
      for (std::size_t i = 0; i < parts; ++i) EXPECT_EQ(calls[i].load(), 1) << threads << " threads, part " << i;
      if (threads > 1 && parts >= 1000) {
        EXPECT_GT(ids.size(), 1u) << threads << " threads";
      }
      if (threads == 1 && parts > 0) {
        EXPECT_EQ(ids, std::set<std::thread::id>{std::this_thread::get_id()});
      }
    }
  }
}

// A worker polls for 50 us after a job, then sleeps: a job given at once and one given long after both reach it.
TEST(WorkerPool, AJobReachesWorkersThatPollAndWorkersThatSleep) {
  WorkerPool pool(2);
  for (const auto pause : {std::chrono::microseconds(0), std::chrono::microseconds(20'000)}) {
    for (int job = 0; job < 5; ++job) {
      std::this_thread::sleep_for(pause);
      std::mutex mutex;
      std::set<std::thread::id> ids;
      std::atomic<int> calls{0};
      // 51 ms of parts: time for a sleeping worker to be woken even on a loaded machine.
      pool.run(256, [&](std::size_t) {
        ++calls;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        std::lock_guard lock(mutex);
        ids.insert(std::this_thread::get_id());
      });
      EXPECT_EQ(calls.load(), 256) << pause.count() << " us pause";
      EXPECT_EQ(ids.size(), 2u) << pause.count() << " us pause, job " << job;
    }
  }
}

TEST(WorkerPool, APartsExceptionReachesTheCallerAndThePoolStaysUsable) {
  for (int threads : {1, 2}) {
    WorkerPool pool(threads);
    EXPECT_THROW(pool.run(8, [](std::size_t i) {
      if (i == 5) throw std::runtime_error("part 5");
    }), std::runtime_error);
    std::atomic<int> calls{0};
    pool.run(8, [&](std::size_t) { ++calls; });
    EXPECT_EQ(calls.load(), 8) << threads << " threads";
  }
}

}  // namespace
}  // namespace dualeye
