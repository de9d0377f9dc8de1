// ThreadPool: every index exactly once, on the pool's workers, exceptions rethrown on the caller.
#include "test_support.hpp"

#include "common/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace {

TEST(ThreadPool, RunsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 3, 8}) {
    timejerk::ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (std::size_t n : {0u, 1u, 2u, 7u, 100u, 1000u}) {
      std::vector<std::atomic<int>> hits(n);
      pool.run(n, [&](std::size_t i, int worker) {
        ASSERT_GE(worker, 0);
        ASSERT_LT(worker, threads);
        hits[i].fetch_add(1);
      });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << threads << " " << i;
    }
  }
}

TEST(ThreadPool, ReusesTheSameThreadsAcrossBatches) {
  timejerk::ThreadPool pool(3);
  std::mutex mutex;
  std::set<std::thread::id> ids;
  for (int batch = 0; batch < 500; ++batch)
    pool.run(30, [&](std::size_t, int) {
      std::lock_guard<std::mutex> lock(mutex);
      ids.insert(std::this_thread::get_id());
    });
  // The caller plus two workers, never more, however many batches.
  EXPECT_LE(ids.size(), 3u);
}

TEST(ThreadPool, TasksRunConcurrently) {
  // Tasks 0 and 1 each wait until both have started: only possible on two threads at once
  // (a serial pool would time out here instead of deadlocking).
  timejerk::ThreadPool pool(2);
  std::atomic<int> started{0};
  std::atomic<bool> timed_out{false};
  pool.run(2, [&](std::size_t, int) {
    started.fetch_add(1);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (started.load() < 2)
      if (std::chrono::steady_clock::now() > end) {
        timed_out = true;
        return;
      }
  });
  EXPECT_FALSE(timed_out.load());
}

TEST(ThreadPool, SingleThreadRunsSeriallyOnTheCaller) {
  timejerk::ThreadPool pool(1);
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::size_t> order;
  pool.run(5, [&](std::size_t i, int worker) {
    EXPECT_EQ(worker, 0);
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(i);
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(ThreadPool, RethrowsOnTheCallerAndStaysUsable) {
  for (int threads : {1, 2, 4}) {
    timejerk::ThreadPool pool(threads);
    try {
      pool.run(100, [](std::size_t i, int) {
        if (i == 37) throw std::runtime_error("index 37");
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "index 37");
    }
    std::atomic<int> count{0};
    pool.run(50, [&](std::size_t, int) { count.fetch_add(1); });
    EXPECT_EQ(count.load(), 50);
  }
}

TEST(ThreadPool, SerialFailureStopsAtTheFirstIndex) {
  timejerk::ThreadPool pool(1);
  int calls = 0;
  EXPECT_THROW(pool.run(10,
                        [&](std::size_t i, int) {
                          ++calls;
                          if (i >= 3) throw std::logic_error("late");
                        }),
               std::logic_error);
  EXPECT_EQ(calls, 4);
}

TEST(ThreadPool, CallerFirstRunsOnceOnTheCallerBeforeItJoins) {
  for (int threads : {1, 2}) {
    timejerk::ThreadPool pool(threads);
    const std::thread::id caller = std::this_thread::get_id();
    int side = 0;
    std::atomic<int> count{0};
    std::atomic<bool> caller_ran_a_task_early{false};
    pool.run(
        40,
        [&](std::size_t, int worker) {
          if (worker == 0 && side == 0) caller_ran_a_task_early = true;
          count.fetch_add(1);
        },
        [&] {
          EXPECT_EQ(std::this_thread::get_id(), caller);
          ++side;
        });
    EXPECT_EQ(side, 1);
    EXPECT_EQ(count.load(), 40);
    EXPECT_FALSE(caller_ran_a_task_early.load());
    // Its exception wins over the tasks' and leaves the pool usable.
    EXPECT_THROW(pool.run(
                     10, [](std::size_t, int) { throw std::logic_error("task"); },
                     [] { throw std::out_of_range("side"); }),
                 std::out_of_range);
    pool.run(0, [](std::size_t, int) {}, [&] { ++side; });
    EXPECT_EQ(side, 2);
  }
}

TEST(ThreadPool, RejectsZeroThreads) {
  try {
    timejerk::ThreadPool pool(0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "threads must be >= 1, got 0");
  }
  EXPECT_EQ(timejerk::testing::message_of([] { timejerk::ThreadPool pool(257); }),
            "threads must be <= 256, got 257");
}

// A thread the OS cannot start: the started ones are joined and std::system_error is rethrown.
TEST(ThreadPoolDeathTest, ThreadStartFailureThrowsInsteadOfAborting) {
  EXPECT_EXIT(
      {
        timejerk::testing::limit_address_space();
        try {
          timejerk::ThreadPool pool(timejerk::kMaxThreads);
        } catch (const std::system_error&) {
          std::_Exit(0);
        }
        std::_Exit(1);  // all threads started: the limit did not bite
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
