#include "client/serve/db_progress.h"

#include <algorithm>
#include <cstdio>

namespace hopsweep::serve {

SweepLiveState StoredState(const store::SweepRow& row, const store::SweepCounts& counts) {
  // Rates, the ETA and the workers are the coordinator's alone: unknown here (SweepLiveState).
  protocol::Progress p{.sweep_id = row.id, .name = row.name, .owner = row.owner, .state = row.state,
                       .total = row.total, .done = counts.done, .failed = counts.failed,
                       .duplicates = row.duplicates, .quarantined_jobs = 0, .workers_alive = 0,
                       .samples_per_s = 0, .eta_s = 0, .message = row.message,
                       .refused_samples = row.refused_samples,
                       .recomputed = row.duplicates + row.refused_samples};
  return {std::move(p), ProgressSource::kDatabase, UnixNow()};
}

DatabaseProgress::DatabaseProgress(StorePool& pool, LiveBoard& board, double period_s)
    : pool_(pool), board_(board), loop_(std::chrono::duration<double>(period_s), [this] {
        Step();
        return false;
      }) {}

DatabaseProgress::~DatabaseProgress() = default;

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

void DatabaseProgress::Step() {
  try {
    StorePool::Lease store = pool_.Acquire();
    CountAll(*store);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopsweep serve: progress from the database: %s\n", e.what());
  }
}

}  // namespace hopsweep::serve
