// base::WorkerThreads: helper threads started once and lent to each run.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "base/worker_threads.h"

namespace {

// Counts the calls of one run and the distinct threads that made them; each call waits until
// `together` calls are inside at once, so a run that did not give it that many threads hangs
// (the test's timeout) rather than passing.
struct Probe {
  explicit Probe(int n) : together(n) {}
  void operator()() {
    {
      std::lock_guard<std::mutex> lock(m);
      ids.insert(std::this_thread::get_id());
    }
    ++inside;
    while (inside.load() < together) std::this_thread::yield();
    ++calls;
  }
  int together;
  std::atomic<int> inside{0};
  std::atomic<int> calls{0};
  std::mutex m;
  std::set<std::thread::id> ids;
};

TEST(WorkerThreads, RunsOnTheCallerAndTheAskedNumberOfHelpersAtOnce) {
  base::WorkerThreads workers(3);
  EXPECT_EQ(workers.helpers(), 3);
  for (int threads : {1, 2, 4, 3, 4}) {
    Probe probe(threads);
    workers.run(threads, [&] { probe(); });
    EXPECT_EQ(probe.calls.load(), threads);
    EXPECT_EQ(static_cast<int>(probe.ids.size()), threads);
    EXPECT_EQ(probe.ids.count(std::this_thread::get_id()), 1u);  // the caller is one of them
  }
}

TEST(WorkerThreads, AtMostTheHelpersItHas) {
  base::WorkerThreads workers(1);
  Probe probe(2);
  workers.run(8, [&] { probe(); });
  EXPECT_EQ(probe.calls.load(), 2);
  base::WorkerThreads none(0);
  EXPECT_EQ(none.helpers(), 0);
  int calls = 0;
  none.run(4, [&] { ++calls; });
  EXPECT_EQ(calls, 1);
}

TEST(WorkerThreads, ExceptionsReachTheCallerAndThePoolStaysUsable) {
  base::WorkerThreads workers(2);
  std::atomic<int> calls{0};
  const std::thread::id caller = std::this_thread::get_id();
  EXPECT_THROW(workers.run(3,
                           [&] {
                             ++calls;
                             if (std::this_thread::get_id() != caller)
                               throw std::runtime_error("helper failed");
                           }),
               std::runtime_error);
  EXPECT_EQ(calls.load(), 3);  // every call ran to its end before run() returned
  Probe probe(3);
  workers.run(3, [&] { probe(); });
  EXPECT_EQ(probe.calls.load(), 3);
}

}  // namespace
