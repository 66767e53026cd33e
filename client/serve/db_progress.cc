#include "client/serve/db_progress.h"

#include <algorithm>
#include <cstdio>

namespace hopsweep::serve {

SweepLiveState StoredState(const store::SweepRow& row, const store::SweepCounts& counts) {
  SweepLiveState s;
  s.sweep_id = row.id;
  s.name = row.name;
  s.state = row.state;
  s.total = row.total;
  s.done = counts.done;
  s.failed = counts.failed;
  s.duplicates = row.duplicates;
  s.refused_samples = row.refused_samples;
  s.message = row.message;
  s.source = ProgressSource::kDatabase;
  s.received_at_s = UnixNow();
  return s;
}

DatabaseProgress::DatabaseProgress(StorePool& pool, LiveBoard& board, double period_s)
    : pool_(pool), board_(board), period_s_(period_s), thread_([this] { Loop(); }) {}

DatabaseProgress::~DatabaseProgress() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void DatabaseProgress::CountAll(store::ResultsStore& store) {
  const std::vector<std::string> watched = board_.Watched();
  for (const store::SweepRow& row : store.Sweeps()) {
    if (board_.HasFreshLive(row.id)) continue;
    const std::string final_key =
        protocol::HasEnded(row.state) ? std::string(protocol::Name(row.state)) + std::to_string(row.finished_at) : "";
    Counted& c = counted_[row.id];
    const bool seen = board_.Latest(row.id).has_value();
    if (seen && !final_key.empty() && c.final_key == final_key) continue;
    const bool watching = std::find(watched.begin(), watched.end(), row.id) != watched.end();
    if (seen && final_key.empty() && !watching && UnixNow() - c.at_s < kUnwatchedPeriodS) continue;
    board_.Publish(StoredState(row, store.Counts(row.id)));
    c = {final_key, UnixNow()};
  }
}

void DatabaseProgress::Loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    try {
      StorePool::Lease store = pool_.Acquire();
      CountAll(*store);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hopsweep serve: progress from the database: %s\n", e.what());
    }
    lock.lock();
    wake_.wait_for(lock, std::chrono::duration<double>(period_s_), [&] { return stopping_; });
  }
}

}  // namespace hopsweep::serve
