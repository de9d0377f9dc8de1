#include "thread_pool.hpp"

#include "timejerk/common/errors.hpp"

namespace timejerk {

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) argument_error("threads", "", "must be >= 1, got ", threads);
  if (threads > kMaxThreads)
    argument_error("threads", "", "must be <= ", kMaxThreads, ", got ", threads);
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  try {
    for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { work(w); });
  } catch (...) {
    // Thread creation failed: stop the ones already started before rethrowing.
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    start_.notify_all();
    for (auto& t : workers_) t.join();
    throw;
  }
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::run(std::size_t n, const Task& task, const std::function<void()>& caller_first) {
  if (n == 0) {
    if (caller_first) caller_first();
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    size_ = n;
    next_ = 0;
    failed_ = false;
    error_ = nullptr;
    ++generation_;
  }
  start_.notify_all();
  std::exception_ptr caller_error;
  if (caller_first) {
    try {
      caller_first();
    } catch (...) {
      caller_error = std::current_exception();
      std::lock_guard<std::mutex> lock(mutex_);
      failed_ = true;  // start no further tasks; the running ones finish below
    }
  }
  drain(0);
  std::exception_ptr error;
  {
    // Waits only for tasks that were started: a worker that wakes up late finds the batch
    // exhausted and goes back to sleep, so a slow wake-up never stalls the caller.
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return running_ == 0 && (next_ >= size_ || failed_); });
    task_ = nullptr;
    size_ = 0;
    error = error_;
    error_ = nullptr;
  }
  if (caller_error) std::rethrow_exception(caller_error);
  if (error) std::rethrow_exception(error);
}

void ThreadPool::work(int worker) {
  std::size_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain(worker);
  }
}

void ThreadPool::drain(int worker) {
  std::unique_lock<std::mutex> lock(mutex_);
  // One lock per index: tasks are objective evaluations (microseconds or more), so the lock is
  // cheap next to them. The task pointer is read under the same lock as the index, so a late
  // worker can never run an index of one batch with the task of another.
  while (!failed_ && next_ < size_) {
    const std::size_t index = next_++;
    const Task* task = task_;
    ++running_;
    lock.unlock();
    std::exception_ptr error;
    try {
      (*task)(index, worker);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    --running_;
    if (error) {
      if (!failed_ || index < failed_index_) {
        failed_index_ = index;
        error_ = std::move(error);
      }
      failed_ = true;
    }
  }
  if (running_ == 0) done_.notify_all();
}

}  // namespace timejerk
