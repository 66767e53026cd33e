#include "idl/wire.h"

#include <gtest/gtest.h>

// Every message survives Encode then Decode unchanged, and Decode refuses what no sender of this
// protocol version writes.

namespace hopsweep::wire {
namespace {

protocol::WorkerInfo Worker() { return {"w1", "host-a", "0.1.0+abc", 4}; }

TEST(Wire, WorkRequestRoundTrips) {
  const protocol::WorkRequest in{Worker(), 3, 17, {{"s-1", 4, 2}, {"s-2", 0, 0}}, {{"s-1", 5, 1}}, {{"s-3", 7, 4}}};
  msg::WorkRequest m;
  Encode(in, m);
  protocol::WorkRequest out;
  ASSERT_EQ(Decode(m, out), Decoded::kOk);
  EXPECT_EQ(out, in);
}

TEST(Wire, AssignmentRoundTrips) {
  const protocol::Assignment in{"w1", "s-1", 9, 3, 2048, 4096, {0, 5, 2047}, "name = \"x\"\n", 30000, true};
  msg::JobAssignment m;
  Encode(in, m);
  protocol::Assignment out;
  ASSERT_EQ(Decode(m, out), Decoded::kOk);
  EXPECT_EQ(out, in);
}

protocol::SampleColumns Samples() {
  protocol::SampleColumns c;
  c.Clear(3);
  c.Append(0, 0.25, model::SampleStatus::kOk, protocol::SampleRole::kGridPoint, 110.5f, std::vector<double>{1.5, -2.25, 1e-300}, "");
  c.Append(3, 0.5, model::SampleStatus::kMotorSaturates, protocol::SampleRole::kOptimum, 90.0f, std::vector<double>{4.0, 0, 1}, "needs 61 V");
  return c;
}

protocol::ResultBatch Batch() {
  protocol::ResultBatch b;
  b.worker = {"w1", "host-a", "0.1.0+abc", 0};  // threads do not travel with results
  b.model_version = 2;
  b.sweep_id = "s-1";
  b.job = 7;
  b.attempt = 2;
  b.begin = 14336;
  b.last = true;
  b.samples = protocol::Pack(Samples());
  b.optima.push_back({3, model::OptimumStatus::kOk, 0.29, 0.31, 0.29, true, false, 14});
  b.optima.push_back({4, model::OptimumStatus::kMotorInfeasible, 0, 0, std::nullopt, false, true, 9});
  return b;
}

TEST(Wire, ResultBatchRoundTrips) {
  const protocol::ResultBatch in = Batch();
  msg::ResultBatch m;
  Encode(protocol::ResultBatch(in), m);
  protocol::ResultBatch out;
  ASSERT_EQ(Decode(m, out), Decoded::kOk);
  EXPECT_EQ(out, in);  // an unset theta0_crit comes back unset (NaN on the wire)
  protocol::SampleColumns samples;
  ASSERT_TRUE(protocol::Unpack(out.samples, samples));
  EXPECT_EQ(samples, Samples()) << "the packed samples travel byte for byte";
}

TEST(Wire, AReusedResultMessageCarriesOnlyTheNewBatch) {
  msg::ResultBatch m;
  Encode(Batch(), m);
  protocol::ResultBatch smaller = Batch();
  protocol::SampleColumns one;
  one.Clear(3);
  one.AppendRow(Samples(), 1);
  smaller.samples = protocol::Pack(one);
  smaller.optima.clear();
  Encode(protocol::ResultBatch(smaller), m);
  protocol::ResultBatch out;
  ASSERT_EQ(Decode(m, out), Decoded::kOk);
  EXPECT_EQ(out, smaller);
}

TEST(Wire, ControlRequestAndReplyRoundTrip) {
  for (protocol::ControlCommand c : {protocol::ControlCommand::kSubmit, protocol::ControlCommand::kCancel,
                                     protocol::ControlCommand::kList, protocol::ControlCommand::kStatus,
                                     protocol::ControlCommand::kQuery, protocol::ControlCommand::kRetry}) {
    const protocol::ControlRequest in{"client-1", "client-1-4", c, "s-1", "ehat < 6"};
    msg::ControlRequest m;
    Encode(in, m);
    protocol::ControlRequest out;
    ASSERT_EQ(Decode(m, out), Decoded::kOk);
    EXPECT_EQ(out, in);
  }
  const protocol::ControlReply in{"client-1", "client-1-4", false, "unknown sweep id s-9", 3, true, "{}"};
  msg::ControlReply m;
  Encode(in, m);
  protocol::ControlReply out;
  ASSERT_EQ(Decode(m, out), Decoded::kOk);
  EXPECT_EQ(out, in);
}

TEST(Wire, ProgressRoundTrips) {
  const protocol::Progress in{"s-1", "paper", "CN=alice,OU=client,O=hopsweep", protocol::SweepState::kCancelled,
                              3872, 1000, 12, 3, 1, 2, 5200.5, -1, "cancelled with 1000 of 3872 points done", 4040, 77};
  msg::Progress m;
  Encode(in, m);
  protocol::Progress out;
  ASSERT_EQ(Decode(m, out), Decoded::kOk);
  EXPECT_EQ(out, in);
  protocol::Progress incomplete = in;  // the last state number: still in range
  incomplete.state = protocol::SweepState::kIncomplete;
  Encode(incomplete, m);
  ASSERT_EQ(Decode(m, out), Decoded::kOk);
  EXPECT_EQ(out, incomplete);
}

TEST(Wire, AnotherProtocolVersionIsRefusedUnread) {
  msg::ResultBatch m;
  Encode(Batch(), m);
  m.protocol_version(msg::PROTOCOL_VERSION + 1);
  protocol::ResultBatch out;
  EXPECT_EQ(Decode(m, out), Decoded::kWrongVersion);
  msg::Progress p;
  p.protocol_version(0);
  protocol::Progress progress;
  EXPECT_EQ(Decode(p, progress), Decoded::kWrongVersion);
}

TEST(Wire, EnumNumbersOutOfRangeAndUnpackedSamplesAreMalformed) {
  msg::ResultBatch m;
  protocol::ResultBatch out;
  Encode(Batch(), m);
  m.samples({1, 2, 3});  // not a packed block (sample_block_test checks the blocks themselves)
  EXPECT_EQ(Decode(m, out), Decoded::kMalformed);
  Encode(Batch(), m);
  m.optima()[0].status(3);
  EXPECT_EQ(Decode(m, out), Decoded::kMalformed);
  msg::Progress p;
  Encode(protocol::Progress{"s-1", "x", "", protocol::SweepState::kDone, 1, 1, 0, 0, 0, 0, 0, 0, "", 0, 0}, p);
  p.state(5);  // one past kIncomplete
  protocol::Progress progress;
  EXPECT_EQ(Decode(p, progress), Decoded::kMalformed);
}

TEST(Wire, ShapesNoSenderWritesAreMalformed) {
  msg::WorkRequest r;
  Encode(protocol::WorkRequest{Worker(), 1, 0, {}, {}, {}}, r);
  r.worker_id("");
  protocol::WorkRequest request;
  EXPECT_EQ(Decode(r, request), Decoded::kMalformed);
  Encode(protocol::WorkRequest{Worker(), 1, 0, {}, {}, {}}, r);
  r.threads(0);
  EXPECT_EQ(Decode(r, request), Decoded::kMalformed);

  msg::JobAssignment a;
  Encode(protocol::Assignment{"w1", "s-1", 0, 0, 5, 5, {}, "", 1000, false}, a);  // empty range
  protocol::Assignment assignment;
  EXPECT_EQ(Decode(a, assignment), Decoded::kMalformed);

  msg::ResultBatch b;
  protocol::ResultBatch nameless = Batch();
  nameless.worker.id.clear();
  Encode(std::move(nameless), b);
  protocol::ResultBatch batch;
  EXPECT_EQ(Decode(b, batch), Decoded::kMalformed);
}

TEST(Wire, AnUnknownCommandKeepsTheIdsForTheErrorReply) {
  msg::ControlRequest m;
  Encode(protocol::ControlRequest{"client-1", "client-1-0", protocol::ControlCommand::kList, "", ""}, m);
  m.command("frobnicate");
  protocol::ControlRequest out;
  EXPECT_EQ(Decode(m, out), Decoded::kUnknownCommand);
  EXPECT_EQ(out.client_id, "client-1");
  EXPECT_EQ(out.request_id, "client-1-0");
}

}  // namespace
}  // namespace hopsweep::wire
