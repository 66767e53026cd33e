#include <gtest/gtest.h>

#include "client/commands/stored_rows.h"
#include "core/protocol/control_bodies.h"
#include "core/store/sweep_json.h"

// A list entry is one typed record: store::SummaryOf a stored sweep encodes to exactly the
// JSON the coordinator's list reply has (store::SweepToJson), and decodes back unchanged.

namespace hopsweep::client {
namespace {

store::SweepRow Row(protocol::SweepState state) {
  store::SweepRow row;
  row.id = "paper-1a2b3c";
  row.owner = "CN=alice";
  row.name = "paper";
  row.state = state;
  row.total = 3872;
  row.created_at = 1798000000.25;
  row.finished_at = state == protocol::SweepState::kRunning ? 0 : 1798000042.5;
  row.duplicates = 7;
  row.refused_samples = 40;
  row.message = "2 jobs quarantined";
  return row;
}

// The list entry's bytes, as every earlier build wrote them (the coordinator's list reply and
// `list --db` alike): pinned here, since both now come from the one codec.
TEST(SweepListTest, ASummaryEncodesAsTheCoordinatorsListEntry) {
  const store::SweepCounts counts{3000, 12};
  EXPECT_EQ(store::SweepToJson(Row(protocol::SweepState::kIncomplete), counts).dump(),
            R"({"id":"paper-1a2b3c","name":"paper","state":"incomplete","total":3872,"done":3000,"failed":12,)"
            R"("duplicates":7,"refused_samples":40,"recomputed_samples":47,"created_at":1798000000.25,)"
            R"("finished_at":1798000042.5,"message":"2 jobs quarantined","owner":"CN=alice"})");
  for (protocol::SweepState state : {protocol::SweepState::kRunning, protocol::SweepState::kIncomplete}) {
    const store::SweepRow row = Row(state);
    EXPECT_EQ(protocol::Json(store::SummaryOf(row, counts)).dump(), store::SweepToJson(row, counts).dump());
  }
}

TEST(SweepListTest, AListRoundTrips) {
  const std::vector<protocol::SweepSummary> list = {store::SummaryOf(Row(protocol::SweepState::kDone), {3872, 0}),
                                                    store::SummaryOf(Row(protocol::SweepState::kRunning), {5, 1})};
  EXPECT_EQ(protocol::ParseBody<std::vector<protocol::SweepSummary>>(protocol::Json(list).dump()), list);
  EXPECT_EQ(protocol::Json(list[0]).at("recomputed_samples"), 47u);
}

}  // namespace
}  // namespace hopsweep::client
