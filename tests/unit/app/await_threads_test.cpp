// app::await_other_threads: render waits for library pool threads told to stop before it exits.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "app/cli.h"

namespace {

using std::chrono::milliseconds;

TEST(AwaitOtherThreads, AloneReturnsAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(app::await_other_threads(milliseconds(500)));
  EXPECT_LT(std::chrono::steady_clock::now() - start, milliseconds(400));
}

TEST(AwaitOtherThreads, WaitsForAThreadOnItsWayOut) {
  std::thread leaving([] { std::this_thread::sleep_for(milliseconds(30)); });
  leaving.detach();  // as a stopped pool's threads are: nobody joins them
  EXPECT_TRUE(app::await_other_threads(milliseconds(5000)));
}

TEST(AwaitOtherThreads, GivesUpAfterTheLimit) {
  std::atomic<bool> stop{false};
  std::thread staying([&] {
    while (!stop.load()) std::this_thread::sleep_for(milliseconds(1));
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(app::await_other_threads(milliseconds(50)));
  EXPECT_GE(std::chrono::steady_clock::now() - start, milliseconds(50));
  stop = true;
  staying.join();
}

}  // namespace
