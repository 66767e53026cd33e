#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/store/results_store.h"

// Read-only connections to the results database, shared by the request threads. A SQLite
// connection is used by one thread at a time, and each kept connection keeps its page cache
// warm; at most `size` are open, and a request waits for a free one rather than opening more.

namespace hopsweep::serve {

class StorePool {
 public:
  StorePool(std::string path, std::size_t size);  // opens one at once: a bad --db fails here

  class Lease {
   public:
    Lease(StorePool& pool, std::unique_ptr<store::ResultsStore> store) : pool_(&pool), store_(std::move(store)) {}
    Lease(Lease&& other) noexcept = default;
    ~Lease();
    store::ResultsStore& operator*() const { return *store_; }
    store::ResultsStore* operator->() const { return store_.get(); }

   private:
    StorePool* pool_;
    std::unique_ptr<store::ResultsStore> store_;
  };

  Lease Acquire();
  const std::string& path() const { return path_; }

 private:
  void Release(std::unique_ptr<store::ResultsStore> store);

  std::string path_;
  std::size_t size_;
  std::size_t open_ = 0;
  std::mutex mutex_;
  std::condition_variable freed_;
  std::vector<std::unique_ptr<store::ResultsStore>> idle_;
};

}  // namespace hopsweep::serve
