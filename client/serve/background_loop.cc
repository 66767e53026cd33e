#include "client/serve/background_loop.h"

#include <utility>

namespace hopsweep::serve {

BackgroundLoop::BackgroundLoop(std::chrono::duration<double> period, Step step)
    : period_(period), step_(std::move(step)), thread_([this] { Run(); }) {}

BackgroundLoop::~BackgroundLoop() { Stop(); }

void BackgroundLoop::Wake() {
  {
    std::lock_guard lock(mutex_);
    woken_ = true;
  }
  wake_.notify_all();
}

void BackgroundLoop::Stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void BackgroundLoop::Run() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    const bool more = step_();
    lock.lock();
    if (!more) wake_.wait_for(lock, period_, [&] { return stopping_ || woken_; });
    woken_ = false;
  }
}

}  // namespace hopsweep::serve
