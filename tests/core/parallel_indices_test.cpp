// forEachIndexInParallel, the work queue under `identify --jobs` and the Identification
// page: every index runs once on the threads asked for, the first failure is rethrown after
// the running tasks return and stops further taking, and `stopped` stops the taking.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/util/parallel_indices.h"

namespace spud {
namespace {

TEST(ParallelIndices, EveryIndexRunsOnceOnTheThreadsAskedFor) {
  for (const int workers : {1, 2, 3}) {
    std::vector<std::atomic<int>> runs(25);
    std::mutex mutex;
    std::set<std::thread::id> threads;
    std::atomic<int> holding{0};
    forEachIndexInParallel(runs.size(), workers, [&](std::size_t k) {
      ++runs[k];
      {
        const std::lock_guard<std::mutex> lock(mutex);
        threads.insert(std::this_thread::get_id());
      }
      // The first `workers` tasks wait for each other (5 s at most): they run at once.
      if (k < static_cast<std::size_t>(workers)) {
        ++holding;
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (holding < workers && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
    for (std::size_t k = 0; k < runs.size(); ++k) EXPECT_EQ(runs[k], 1) << k;
    EXPECT_EQ(threads.size(), static_cast<std::size_t>(workers));
    if (workers == 1) {
      EXPECT_EQ(*threads.begin(), std::this_thread::get_id());  // no thread of its own
    }
  }
  forEachIndexInParallel(0, 2, [](std::size_t) { FAIL() << "no index to run"; });
}

TEST(ParallelIndices, TheFirstFailureIsRethrownAndStopsTheTaking) {
  std::atomic<int> ran{0};
  EXPECT_THROW(forEachIndexInParallel(100, 2,
                                      [&](std::size_t k) {
                                        ++ran;
                                        if (k == 3) throw std::runtime_error("record 3 failed");
                                        std::this_thread::sleep_for(std::chrono::milliseconds(1));
                                      }),
               std::runtime_error);
  EXPECT_GE(ran, 4);
  EXPECT_LE(ran, 6);  // the other worker finishes the one it holds and may have taken one more
}

TEST(ParallelIndices, StoppedEndsTheTakingBetweenTasks) {
  std::atomic<int> ran{0};
  forEachIndexInParallel(50, 2, [&](std::size_t) { ++ran; }, [&] { return ran >= 5; });
  EXPECT_GE(ran, 5);
  EXPECT_LE(ran, 6);
}

}  // namespace
}  // namespace spud
