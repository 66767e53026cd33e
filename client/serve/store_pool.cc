#include "client/serve/store_pool.h"

namespace hopsweep::serve {

StorePool::StorePool(std::string path, std::size_t size) : path_(std::move(path)), size_(size) {
  idle_.push_back(std::make_unique<store::ResultsStore>(path_, store::ResultsStore::Access::kRead));
  open_ = 1;
}

StorePool::Lease::~Lease() {
  if (store_) pool_->Release(std::move(store_));
}

StorePool::Lease StorePool::Acquire() {
  std::unique_lock lock(mutex_);
  freed_.wait(lock, [&] { return !idle_.empty() || open_ < size_; });
  if (!idle_.empty()) {
    std::unique_ptr<store::ResultsStore> store = std::move(idle_.back());
    idle_.pop_back();
    return Lease(*this, std::move(store));
  }
  ++open_;
  lock.unlock();
  try {
    return Lease(*this, std::make_unique<store::ResultsStore>(path_, store::ResultsStore::Access::kRead));
  } catch (...) {
    std::lock_guard relock(mutex_);
    --open_;
    freed_.notify_one();
    throw;
  }
}

void StorePool::Release(std::unique_ptr<store::ResultsStore> store) {
  std::lock_guard lock(mutex_);
  idle_.push_back(std::move(store));
  freed_.notify_one();
}

}  // namespace hopsweep::serve
