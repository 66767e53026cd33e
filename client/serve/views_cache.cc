#include "client/serve/views_cache.h"

#include <algorithm>

namespace hopsweep::serve {
namespace {

// A sweep nobody asked for in this long is no longer recomputed (its views stay until evicted).
constexpr double kInterestS = 300;
// How long the background thread sleeps when nothing is due.
constexpr auto kIdleWait = std::chrono::milliseconds(500);

}  // namespace

ViewsCache::ViewsCache(StorePool& pool, const LiveBoard& board, Builder builder, const ServerLimits& limits)
    : pool_(pool), board_(board), builder_(std::move(builder)), limits_(limits), loop_(kIdleWait, [this] {
        return Step();
      }) {}

ViewsCache::~ViewsCache() = default;

std::shared_ptr<const SweepViews> ViewsCache::Get(const std::string& sweep_id) {
  std::lock_guard lock(mutex_);
  auto [it, inserted] = entries_.try_emplace(sweep_id);
  it->second.wanted_at_s = UnixNow();
  lru_.remove(sweep_id);
  lru_.push_front(sweep_id);
  if (inserted) {
    Evict();
    loop_.Wake();  // a new sweep is computed now, not at the end of the idle wait
  }
  return it->second.views;
}

ViewsCache::Status ViewsCache::StatusOf(const std::string& sweep_id) const {
  std::lock_guard lock(mutex_);
  Status s;
  const auto it = entries_.find(sweep_id);
  if (it == entries_.end()) return s;
  s.error = it->second.error;
  if (it->second.views) {
    s.phase = Phase::kReady;
    s.recomputing = computing_ == sweep_id;
  } else if (computing_ == sweep_id) {
    s.phase = Phase::kComputing;
  }
  return s;
}

std::size_t ViewsCache::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

bool ViewsCache::busy() const {
  std::lock_guard lock(mutex_);
  return !computing_.empty();
}

std::string ViewsCache::NextToCompute(store::ResultsStore& store) {
  struct Candidate {
    std::string id;
    std::shared_ptr<const SweepViews> views;
    double checked_at_s;
    bool failed;
  };
  std::vector<Candidate> candidates;
  const double now = UnixNow();
  {
    std::lock_guard lock(mutex_);
    for (const std::string& id : lru_) {  // most recently wanted first
      const Entry& e = entries_.at(id);
      if (now - e.wanted_at_s > kInterestS) continue;
      if (!e.views && e.error.empty()) return id;
      candidates.push_back({id, e.views, e.checked_at_s, !e.error.empty()});
    }
  }
  for (const Candidate& c : candidates) {
    if (now - c.checked_at_s < limits_.recompute_interval_s) continue;
    {
      std::lock_guard lock(mutex_);
      if (auto it = entries_.find(c.id); it != entries_.end()) it->second.checked_at_s = now;
    }
    if (c.failed) return c.id;  // try again, at most every interval
    // A computation that takes long (~40 s at 10^6 points) is not repeated back to back: the
    // dashboard then uses at most a third of a core on it.
    if (now - c.views->computed_at_s < std::max(limits_.recompute_interval_s, 2 * c.views->compute_s)) continue;
    // The board's count (DatabaseProgress's, or the coordinator's, which runs a little ahead
    // of the stored one): counting here would cost ~1-2 s per 10^6 points.
    const std::optional<store::SweepRow> row = store.Sweep(c.id);
    const std::optional<SweepLiveState> known = board_.Latest(c.id);
    if (!row || !known) continue;
    if (row->state != c.views->state || known->progress.done != c.views->done) return c.id;
  }
  return "";
}

bool ViewsCache::Step() {
  std::string id;
  std::shared_ptr<const SweepViews> views;
  std::string error;
  try {
    StorePool::Lease store = pool_.Acquire();
    id = NextToCompute(*store);
    if (!id.empty()) {
      {
        std::lock_guard lock(mutex_);
        computing_ = id;
      }
      const std::optional<store::SweepRow> row = store->Sweep(id);
      const bool ended = row && protocol::HasEnded(row->state);
      views = std::make_shared<const SweepViews>(builder_(*store, id, ended));
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (id.empty()) return false;
  Store(id, std::move(views), error.empty() && !views ? "no views" : error);
  return true;
}

void ViewsCache::Store(const std::string& sweep_id, std::shared_ptr<const SweepViews> views, const std::string& error) {
  std::lock_guard lock(mutex_);
  computing_.clear();
  auto it = entries_.find(sweep_id);
  if (it == entries_.end()) return;  // evicted meanwhile
  it->second.error = views ? "" : error;
  it->second.checked_at_s = UnixNow();
  if (views) {
    const std::size_t bytes = views->Bytes();
    bytes_ += bytes - it->second.bytes;
    it->second.bytes = bytes;
    it->second.views = std::move(views);
  }
  Evict();
}

void ViewsCache::Evict() {
  auto entry_count_over = [&] { return entries_.size() > limits_.cache_sweeps; };
  // The most recently used entry always stays, even when it alone is over the byte bound.
  while (lru_.size() > 1 && (entry_count_over() || bytes_ > limits_.cache_bytes)) {
    const std::string victim = lru_.back();
    lru_.pop_back();
    const auto it = entries_.find(victim);
    bytes_ -= it->second.bytes;
    entries_.erase(it);
  }
}

}  // namespace hopsweep::serve
