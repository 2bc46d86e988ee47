#include "base/worker_threads.h"

#include <algorithm>

namespace base {

WorkerThreads::WorkerThreads(int helpers) {
  for (int t = 0; t < helpers; ++t) threads_.emplace_back([this] { loop(); });
}

WorkerThreads::~WorkerThreads() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerThreads::run(int threads, const std::function<void()>& task) {
  std::lock_guard<std::mutex> serial(run_mutex_);
  const int n = std::clamp(threads - 1, 0, helpers());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    wanted_ = n;
    taken_ = 0;
    running_ = n;
    error_ = nullptr;
    ++generation_;
  }
  if (n > 0) wake_.notify_all();
  std::exception_ptr mine;
  try {
    task();
  } catch (...) {
    mine = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return running_ == 0; });
  task_ = nullptr;
  if (mine) std::rethrow_exception(mine);
  if (error_) std::rethrow_exception(error_);
}

void WorkerThreads::loop() {
  uint64_t seen = 0;  // the last run this thread took part in
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || (generation_ != seen && taken_ < wanted_); });
    if (stop_) return;
    seen = generation_;
    ++taken_;
    const std::function<void()>* task = task_;
    lock.unlock();
    std::exception_ptr failed;
    try {
      (*task)();
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    if (failed && !error_) error_ = failed;
    if (--running_ == 0) done_.notify_all();
  }
}

}  // namespace base
