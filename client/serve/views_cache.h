#pragma once

#include <functional>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "client/serve/background_loop.h"
#include "client/serve/live_board.h"
#include "client/serve/server_limits.h"
#include "client/serve/store_pool.h"
#include "client/serve/sweep_views.h"

// Each looked-at sweep's views (optima, errors, fits, SVG figures), computed in one background
// thread and handed out as they are: a request never waits for a computation. A sweep's views
// are recomputed when its stored count or state has changed, at most every
// recompute_interval_s (or twice the last computation's time, when longer); sweeps nobody asked for in a while are not recomputed, and the least
// recently used are dropped beyond cache_sweeps entries or cache_bytes, so the cache's size
// does not grow with the sweeps' sizes.

namespace hopsweep::serve {

class ViewsCache {
 public:
  // ended: whether the sweep is done or cancelled (the builder then also fits the surface).
  using Builder = std::function<SweepViews(store::ResultsStore& store, const std::string& sweep_id, bool ended)>;
  ViewsCache(StorePool& pool, const LiveBoard& board, Builder builder, const ServerLimits& limits);
  ~ViewsCache();
  ViewsCache(const ViewsCache&) = delete;
  ViewsCache& operator=(const ViewsCache&) = delete;

  // The views held now (nullptr: none yet), and the sweep is marked as wanted.
  std::shared_ptr<const SweepViews> Get(const std::string& sweep_id);

  enum class Phase { kPending, kComputing, kReady };
  struct Status {
    Phase phase = Phase::kPending;
    bool recomputing = false;  // ready, and a newer computation runs
    std::string error;         // the last computation failed with this
  };
  Status StatusOf(const std::string& sweep_id) const;
  std::size_t bytes() const;
  // Whether a computation runs now (the destructor waits for it to end).
  bool busy() const;

 private:
  struct Entry {
    std::shared_ptr<const SweepViews> views;
    std::size_t bytes = 0;     // views->Bytes(), taken once
    double wanted_at_s = 0;    // last Get
    double checked_at_s = 0;   // last look at the stored count
    std::string error;
  };
  // Computes the sweep that most needs it, if any; whether one was computed.
  bool Step();
  // The sweep that most needs a computation now, or "".
  std::string NextToCompute(store::ResultsStore& store);
  void Store(const std::string& sweep_id, std::shared_ptr<const SweepViews> views, const std::string& error);
  void Evict();

  StorePool& pool_;
  const LiveBoard& board_;
  Builder builder_;
  ServerLimits limits_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
  std::list<std::string> lru_;  // most recently used first
  std::string computing_;
  std::size_t bytes_ = 0;
  BackgroundLoop loop_;  // last: its step uses the rest
};

}  // namespace hopsweep::serve
