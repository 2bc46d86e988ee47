// Helper threads started once and lent to each parallel run. A program starts them before
// anything that holds the dynamic loader's lock for long: render's background dlopen of
// OpenImageIO (image/module.h) holds it for ~0.3 s, and pthread_create waits for that lock
// (each new thread's TLS is set up under it), so threads started per frame would stall there.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace base {

class WorkerThreads {
 public:
  // Starts `helpers` threads (values < 1 start none) that wait for run().
  explicit WorkerThreads(int helpers);
  // Stops and joins the threads (a run in progress finishes first).
  ~WorkerThreads();
  WorkerThreads(const WorkerThreads&) = delete;
  WorkerThreads& operator=(const WorkerThreads&) = delete;

  int helpers() const { return static_cast<int>(threads_.size()); }

  // Runs `task` on the calling thread and at once on min(threads − 1, helpers()) helper
  // threads, and returns when every one of those calls has returned. The first exception a
  // call throws is rethrown here (the caller's own first). One run at a time: concurrent
  // callers wait for each other.
  void run(int threads, const std::function<void()>& task);

 private:
  void loop();

  std::vector<std::thread> threads_;
  std::mutex run_mutex_;  // serialises run()
  std::mutex mutex_;      // guards what follows
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void()>* task_ = nullptr;
  uint64_t generation_ = 0;  // raised by each run()
  int wanted_ = 0;           // helpers the current run asks for
  int taken_ = 0;            // helpers that have taken its task
  int running_ = 0;          // helpers of the current run not yet finished
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace base
