#pragma once

#include <map>
#include <string>

#include "client/serve/background_loop.h"
#include "client/serve/live_board.h"
#include "client/serve/store_pool.h"

// Progress from the database: every sweep's state and counts, published to the board as
// ProgressSource::kDatabase, so no request ever counts a sweep itself (counting 10^6 stored
// points takes ~1-2 s). A finished sweep is counted once; a running one every period while
// someone watches it, else every kUnwatchedPeriodS; none while a coordinator reports on it
// live (a live message younger than LiveBoard::kLiveFreshS wins over these).

namespace hopsweep::serve {

class DatabaseProgress {
 public:
  static constexpr double kUnwatchedPeriodS = 10;
  DatabaseProgress(StorePool& pool, LiveBoard& board, double period_s = 1.0);
  ~DatabaseProgress();
  DatabaseProgress(const DatabaseProgress&) = delete;
  DatabaseProgress& operator=(const DatabaseProgress&) = delete;

 private:
  void Step();
  void CountAll(store::ResultsStore& store);

  struct Counted {
    std::string final_key;  // state and finished_at when the counts were final; "" while running
    double at_s = 0;
  };
  std::map<std::string, Counted> counted_;

  StorePool& pool_;
  LiveBoard& board_;
  BackgroundLoop loop_;  // last: its step uses the rest
};

// The state of a stored sweep as the board holds it, from its row and counts.
SweepLiveState StoredState(const store::SweepRow& row, const store::SweepCounts& counts);

}  // namespace hopsweep::serve
