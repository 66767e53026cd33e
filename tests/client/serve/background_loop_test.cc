#include "client/serve/background_loop.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

// The loop runs its step, waits its period between steps unless woken or told there is more,
// and stops only after the running step ends.

namespace hopsweep::serve {
namespace {

using namespace std::chrono_literals;

// Polls until the condition holds, at most `limit`.
template <class F>
bool Eventually(F condition, std::chrono::milliseconds limit = 2000ms) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// A step that counts itself and has never more to do.
BackgroundLoop::Step Counting(std::atomic<int>& steps) {
  return [&steps] {
    ++steps;
    return false;
  };
}

TEST(BackgroundLoopTest, RunsAtOnceThenWaitsItsPeriod) {
  std::atomic<int> steps{0};
  BackgroundLoop loop(1h, Counting(steps));
  ASSERT_TRUE(Eventually([&] { return steps == 1; }));
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(steps, 1) << "the next step waits for the period";
}

TEST(BackgroundLoopTest, WakeEndsTheWait) {
  std::atomic<int> steps{0};
  BackgroundLoop loop(1h, Counting(steps));
  ASSERT_TRUE(Eventually([&] { return steps == 1; }));
  loop.Wake();
  EXPECT_TRUE(Eventually([&] { return steps == 2; })) << "woken, it steps again within the hour";
}

TEST(BackgroundLoopTest, AStepWithMoreToDoRunsAgainAtOnce) {
  std::atomic<int> steps{0};
  BackgroundLoop loop(1h, [&] { return ++steps < 5; });
  EXPECT_TRUE(Eventually([&] { return steps == 5; }));
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(steps, 5);
}

TEST(BackgroundLoopTest, StopWaitsForTheRunningStepAndRunsNoOther) {
  std::atomic<bool> inside{false}, finished{false};
  std::atomic<int> steps{0};
  BackgroundLoop loop(0ms, [&] {
    ++steps;
    inside = true;
    std::this_thread::sleep_for(100ms);
    finished = true;
    return true;
  });
  ASSERT_TRUE(Eventually([&] { return inside.load(); }));
  loop.Stop();
  EXPECT_TRUE(finished);
  EXPECT_EQ(steps, 1);
  loop.Stop();  // twice is fine
}

}  // namespace
}  // namespace hopsweep::serve
