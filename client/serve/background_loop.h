#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

// The dashboard's background work, each on one thread of its own: a step run again and again,
// with a wait of `period` between steps that Wake() ends early, until Stop(). The step runs
// without the loop's lock held; its owner guards its own data. Declare the loop after everything
// its step uses (or Stop() it first in the owner's destructor): Stop() waits for a running step.

namespace hopsweep::serve {

class BackgroundLoop {
 public:
  // Returns true when it has more to do at once (no wait before the next step).
  using Step = std::function<bool()>;

  BackgroundLoop(std::chrono::duration<double> period, Step step);
  ~BackgroundLoop();  // Stop()
  BackgroundLoop(const BackgroundLoop&) = delete;
  BackgroundLoop& operator=(const BackgroundLoop&) = delete;

  // Ends the current wait now, or the next one as soon as it begins if a step is running.
  void Wake();
  // No step after the running one; waits for it. Safe to call twice.
  void Stop();

 private:
  void Run();

  std::chrono::duration<double> period_;
  Step step_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool woken_ = false;
  std::thread thread_;  // last: starts once the rest is made
};

}  // namespace hopsweep::serve
