#include "core/protocol/control_bodies.h"

#include <gtest/gtest.h>

// Each control reply body survives encode -> text -> decode unchanged, and the texts below (the
// coordinator's replies as it has sent them: `hopsweep status --json` prints them) decode and
// encode again byte for byte, so the typed codec neither renames, reorders nor drops a field.

namespace hopsweep::protocol {
namespace {

template <class Body>
Body RoundTrip(const Body& body) {
  return ParseBody<Body>(Json(body).dump());
}

template <class Body>
std::string Reencoded(const std::string& text) {
  return Json(ParseBody<Body>(text)).dump();
}

Progress SomeProgress() {
  return {.sweep_id = "paper-1a2b3c", .name = "paper", .owner = "CN=alice", .state = SweepState::kIncomplete,
          .total = 3872, .done = 3000, .failed = 12, .duplicates = 7, .quarantined_jobs = 2, .workers_alive = 0,
          .samples_per_s = 1234.5, .eta_s = -1, .message = "2 jobs quarantined", .refused_samples = 40,
          .recomputed = 47};
}

TEST(ControlBodiesTest, SubmitRoundTripsAndKeepsItsAlphabeticalKeys) {
  const SubmitReply r{"paper-1a2b3c", 3872, 32};
  EXPECT_EQ(RoundTrip(r), r);
  const std::string text = R"({"jobs":32,"sweep_id":"paper-1a2b3c","total":3872})";
  EXPECT_EQ(Json(r).dump(), text);
  EXPECT_EQ(Reencoded<SubmitReply>(text), text);
}

TEST(ControlBodiesTest, RetryRoundTrips) {
  const RetryReply r{"s-1", 3};
  EXPECT_EQ(RoundTrip(r), r);
  EXPECT_EQ(Json(r).dump(), R"({"retried_jobs":3,"sweep_id":"s-1"})");
}

TEST(ControlBodiesTest, DesignRoundTrips) {
  const DesignReply r{"design-0123456789abcdef"};
  EXPECT_EQ(RoundTrip(r), r);
  EXPECT_EQ(Json(r).dump(), R"({"design_id":"design-0123456789abcdef"})");
}

TEST(ControlBodiesTest, ProgressRoundTripsExceptItsWorkersAliveWhichStatusSendsOnce) {
  const Progress p = SomeProgress();  // its workers_alive 0: not part of a status entry
  EXPECT_EQ(RoundTrip(p), p);
  const Json j = p;
  EXPECT_EQ(j.at("id"), "paper-1a2b3c");
  EXPECT_EQ(j.at("state"), "incomplete");
  EXPECT_EQ(j.at("recomputed_samples"), 47u) << "duplicates + refused_samples";
  EXPECT_FALSE(j.contains("workers_alive"));
}

TEST(ControlBodiesTest, AStateIsItsNameAndOneThisBuildDoesNotKnowReadsAsEnded) {
  for (SweepState s : {SweepState::kRunning, SweepState::kDone, SweepState::kCancelled, SweepState::kHeld,
                       SweepState::kIncomplete}) {
    EXPECT_EQ(Json(s), std::string(Name(s)));
    EXPECT_EQ(Json(s).get<SweepState>(), s);
  }
  Json j = SomeProgress();
  j["state"] = "paused";
  EXPECT_EQ(j.get<Progress>().state, SweepState::kDone);
}

TEST(ControlBodiesTest, StatusRoundTrips) {
  StatusReply r{.workers_alive = 2,
                .sweeps = {SomeProgress(), SomeProgress()},
                .ignored_messages = {1, 2, 3, 4, 5},
                .duplicates = 6, .rewritten_samples = 21, .refused_samples = 7, .reissued_jobs = 8, .reused_points = 9,
                .resent_assignments = 10, .released_jobs = 11, .adopted_jobs = 12, .earlier_holder_batches = 13,
                .dropped_jobs = 14, .crash_reports = 15, .verified_jobs = 22, .verify_mismatches = 23,
                .verify_samples = 24,
                .refused_messages = {16, 17, 18, 19},
                .unauthenticated_participants = 20,
                .workers = {{"w-1", "host-a", 4, "0.9 (abc)", 812.25, 0.125, 5},
                            {"w-2", "host-b", 1, "0.9 (abc)", 0, 3.5, 0}}};
  r.sweeps[1].sweep_id = "other";
  r.sweeps[1].state = SweepState::kRunning;
  EXPECT_EQ(RoundTrip(r), r);
}

TEST(ControlBodiesTest, TheCoordinatorsStatusTextEncodesAgainByteForByte) {
  const std::string text =
      R"({"workers_alive":1,"sweeps":[{"id":"s-1","name":"spec","owner":"","state":"running","total":100,)"
      R"("done":40,"failed":1,"duplicates":0,"refused_samples":3,"recomputed_samples":3,"recomputed":3,)"
      R"("quarantined_jobs":0,"samples_per_s":512.5,"eta_s":0.1171875,"message":""}],)"
      R"("ignored_messages":{"wrong_version":0,"malformed":1,"stale":0,"not_holder":2,"wrong_model":0},)"
      R"("duplicates":0,"rewritten_samples":0,"refused_samples":3,"reissued_jobs":1,"reused_points":0,)"
      R"("resent_assignments":0,"released_jobs":0,"adopted_jobs":0,"earlier_holder_batches":0,"dropped_jobs":0,)"
      R"("crash_reports":0,"verified_jobs":0,"verify_mismatches":0,"verify_samples":0,)"
      R"("refused_messages":{"work_requests":0,"results":0,"controls":0,"foreign_worker_ids":0},)"
      R"("unauthenticated_participants":0,"workers":[{"id":"w-1","host":"h","threads":2,)"
      R"("build_version":"0.9","samples_per_s":0.0,"last_seen_s":0.25,"held_jobs":3}]})";
  EXPECT_EQ(Reencoded<StatusReply>(text), text);
  const StatusReply r = ParseBody<StatusReply>(text);
  ASSERT_EQ(r.sweeps.size(), 1u);
  EXPECT_EQ(r.sweeps[0].refused_samples, 3u);
  EXPECT_EQ(r.workers.at(0).held_jobs, 3u);
}

TEST(ControlBodiesTest, AMissingFieldIsAnErrorNotAZero) {
  EXPECT_THROW(ParseBody<SubmitReply>(R"({"jobs":1,"total":2})"), nlohmann::json::exception);
  EXPECT_THROW(ParseBody<StatusReply>(R"({"workers_alive":1,"sweeps":[]})"), nlohmann::json::exception);
  EXPECT_THROW(ParseBody<RetryReply>(R"({"retried_jobs":"three","sweep_id":"s"})"), nlohmann::json::exception);
}

TEST(ControlBodiesTest, QueryHeaderRoundTrips) {
  const QueryHeader h{{"sweep_id", "idx", "theta0"}};
  EXPECT_EQ(RoundTrip(h), h);
  EXPECT_EQ(Json(h).dump(), R"({"columns":["sweep_id","idx","theta0"]})");
}

}  // namespace
}  // namespace hopsweep::protocol
