// A fixed pool of std::thread workers for data-parallel batches (one batch per PSO iteration).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace timejerk {

/// The most workers a pool (and anything taking a `threads` argument) accepts: far above any
/// useful count, low enough that a typo cannot ask the OS for millions of threads.
inline constexpr int kMaxThreads = 256;

/// `threads` workers: the calling thread (worker 0) and `threads - 1` std::threads started once
/// and kept until destruction. With threads = 1 nothing is started and batches run serially.
///
/// Which worker runs which index depends on timing, so a task must write its result to a slot of
/// its own index; the caller then reduces in index order, which keeps results deterministic.
class ThreadPool {
 public:
  /// A task: `index` in [0, n), `worker` in [0, size()) (e.g. to pick a per-worker objective).
  using Task = std::function<void(std::size_t index, int worker)>;

  /// 1 <= threads <= kMaxThreads (ValueError "threads must be >= 1, got 0" otherwise). If the
  /// OS cannot start a thread, the ones already started are joined and std::system_error is
  /// rethrown (never std::terminate).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// The number of workers, the calling thread included.
  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// Runs task(i, worker) once for every i in [0, n), indices handed out in increasing order to
  /// whichever worker is free, and returns when all have finished. Not re-entrant.
  ///
  /// `caller_first`, if given, runs on the calling thread once the batch has started and before
  /// the caller joins it: serial work overlapped with the batch (the swarm draws its next random
  /// numbers there). It must not touch what the tasks write.
  ///
  /// If tasks throw, no further indices are started, the running ones finish, and the exception
  /// of the lowest failed index is rethrown here, on the calling thread (never std::terminate).
  /// An exception of caller_first stops the batch the same way and takes precedence.
  void run(std::size_t n, const Task& task, const std::function<void()>& caller_first = {});

 private:
  void work(int worker);   // background worker loop
  void drain(int worker);  // runs indices of the current batch until none are left

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;  // a new batch (or shutdown)
  std::condition_variable done_;   // the last running task of a batch finished
  const Task* task_ = nullptr;
  std::size_t size_ = 0;        // indices in the current batch
  std::size_t next_ = 0;        // the next index to hand out
  std::size_t generation_ = 0;  // counts batches, to wake the workers
  int running_ = 0;             // tasks started and not yet finished
  bool stop_ = false;
  bool failed_ = false;
  std::size_t failed_index_ = 0;
  std::exception_ptr error_;
};

}  // namespace timejerk
