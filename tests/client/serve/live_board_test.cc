#include "client/serve/live_board.h"

#include <gtest/gtest.h>

// The board holds each sweep's one progress record: the coordinator's as it came (live) or the
// database's counts in the same record. Its event JSON shows the rate, the ETA and the workers
// only for a live record, a database record never hides a fresh live one, and a publish that
// changes nothing wakes no one.

namespace hopsweep::serve {
namespace {

protocol::Progress Running(std::uint64_t done) {
  return {.sweep_id = "s-1", .name = "paper", .owner = "", .state = protocol::SweepState::kRunning, .total = 100, .done = done,
          .failed = 1, .duplicates = 2, .quarantined_jobs = 0, .workers_alive = 3, .samples_per_s = 250.5,
          .eta_s = 4.25, .message = "", .refused_samples = 5, .recomputed = 7};
}

TEST(LiveBoardTest, TheEventJsonShowsRatesOnlyForALiveRecord) {
  const SweepLiveState live{Running(40), ProgressSource::kLive, 1000.5, 7};
  EXPECT_EQ(ToJson(live).dump(),
            R"({"id":"s-1","name":"paper","state":"running","total":100,"done":40,"failed":1,"duplicates":2,)"
            R"("refused_samples":5,"recomputed_samples":7,"quarantined_jobs":0,"workers_alive":3,)"
            R"("samples_per_s":250.5,"eta_s":4.25,"message":"","source":"live","received_at":1000.5,"version":7})");
  const SweepLiveState stored{Running(40), ProgressSource::kDatabase, 1000.5, 7};
  const nlohmann::ordered_json j = ToJson(stored);
  EXPECT_TRUE(j["workers_alive"].is_null());
  EXPECT_TRUE(j["samples_per_s"].is_null());
  EXPECT_TRUE(j["eta_s"].is_null());
  EXPECT_EQ(j["source"], "database");
  EXPECT_EQ(j["done"], 40u);
}

TEST(LiveBoardTest, ADatabaseRecordNeverHidesAFreshLiveOne) {
  LiveBoard board;
  const double now = UnixNow();
  board.Publish({Running(60), ProgressSource::kLive, now});
  board.Publish({Running(50), ProgressSource::kDatabase, now + 1});  // the committed counts lag
  ASSERT_TRUE(board.Latest("s-1").has_value());
  EXPECT_EQ(board.Latest("s-1")->progress.done, 60u);
  EXPECT_TRUE(board.HasFreshLive("s-1"));
  board.Publish({Running(70), ProgressSource::kDatabase, now + LiveBoard::kLiveFreshS + 1});  // live went quiet
  EXPECT_EQ(board.Latest("s-1")->progress.done, 70u);
  EXPECT_FALSE(board.Latest("s-1")->live());
}

TEST(LiveBoardTest, OnlyAChangeBumpsTheVersion) {
  LiveBoard board;
  const double now = UnixNow();
  board.Publish({Running(10), ProgressSource::kLive, now});
  const std::uint64_t changes = board.changes();
  board.Publish({Running(10), ProgressSource::kLive, now + 0.5});
  EXPECT_EQ(board.changes(), changes);
  EXPECT_EQ(board.Latest("s-1")->version, 1u);
  board.Publish({Running(11), ProgressSource::kLive, now + 1});
  EXPECT_EQ(board.changes(), changes + 1);
  EXPECT_EQ(board.Latest("s-1")->version, 2u);
}

}  // namespace
}  // namespace hopsweep::serve
