// Test helper: publishes messages no hopsweep program would send, on the hopsweep topics.
//   hopsweep_inject coordinator SWEEP_ID   malformed and wrong-version results, work requests
//                                          and control requests
//   hopsweep_inject worker WORKER_ID SPEC  malformed and wrong-version job assignments; those
//                                          that carry a spec carry SPEC (a valid one), so the
//                                          worker could compute them were it to accept them
//   hopsweep_inject assign WORKER_ID SPEC SWEEP_ID
//                                          one well-formed assignment (points 0..9 of SPEC) for
//                                          a sweep the coordinator does not know
//   hopsweep_inject submit SPEC            a raw "submit" control request with SPEC's text,
//                                          past the client's own check of the spec
//   hopsweep_inject cancel SWEEP_ID        a raw "cancel" control request
//   hopsweep_inject results SWEEP_ID       a well-formed, wrong result for point 0 of job 0
//   hopsweep_inject progress SWEEP_ID      a forged "cancelled" progress message for the sweep
//   hopsweep_inject listen SECONDS         an intruder: readers on every topic, writers on two;
//                                          prints how many endpoints matched and samples came
//   hopsweep_inject control COMMAND CLIENT_ID REQUEST_ID [ARGUMENT]
//                                          one control request under chosen ids (inject_control.h)
//   hopsweep_inject take-and-crash WORKER_ID
//                                          a worker that dies on the one job it takes (a poison
//                                          job, as the coordinator sees it)
//   hopsweep_inject forge-point0 SWEEP_ID SPEC
//                                          a stranger's well-formed, wrong result for point 0
//   hopsweep_inject forge VICTIM SECONDS   an insider: answers the victim worker's assignments
//                                          with results claiming to be its, e_hat = 1.0
//   hopsweep_inject hoard ID SECONDS       an insider: 100,000 threads, every job it can get
//                                          named as held, nothing computed
// The identity is $HOPSWEEP_IDENTITY's (none: unsecured). A writer or reader its permissions
// refuse ends the injector with exit code 3 and a "refused locally" line.
// Prints one line per control reply it gets back. Exits 0 when every message was delivered
// (and, for submit, answered).

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "idl/hopsweepPubSubTypes.h"
#include "idl/participant.h"
#include "idl/topics.h"
#include "core/model/sample_fields.h"
#include "core/protocol/sample_block.h"
#include "tests/integration/inject_control.h"
#include "tests/integration/inject_jobs.h"
#include "tests/integration/inject_insiders.h"
#include "tests/integration/inject_roles.h"

namespace fdds = eprosima::fastdds::dds;
namespace hdds = hopsweep::dds;
namespace msg = hopsweep::msg;
using hopsweep::inject::WaitMatched;

namespace {

template <typename Message>
Message Versioned(std::uint16_t version) {
  Message m;
  m.protocol_version(version);
  return m;
}

int InjectCoordinator(hdds::Participant& p, const std::string& sweep_id) {
  auto* results = p.CreateWriter(p.TopicFor(hdds::kResultTopic, new msg::ResultBatchPubSubType()));
  auto* requests = p.CreateWriter(p.TopicFor(hdds::kWorkRequestTopic, new msg::WorkRequestPubSubType()));
  auto* controls = p.CreateWriter(p.TopicFor(hdds::kControlRequestTopic, new msg::ControlRequestPubSubType()));
  auto* replies = p.CreateReader(p.TopicFor(hdds::kControlReplyTopic, new msg::ControlReplyPubSubType()));
  if (!WaitMatched(results) || !WaitMatched(requests) || !WaitMatched(controls)) return 1;

  auto wrong = Versioned<msg::ResultBatch>(99);  // wrong version
  wrong.sweep_id(sweep_id);
  results->write(&wrong);
  // A well-formed block of one sample, to put in batches that are wrong elsewhere.
  hopsweep::protocol::SampleColumns one;
  one.Clear(hopsweep::model::SampleFields().size());
  one.Append(0, 0.1, hopsweep::model::SampleStatus::kOk, hopsweep::protocol::SampleRole::kGridPoint, 1.0f,
             std::vector<double>(hopsweep::model::SampleFields().size(), 1.0), "");
  const std::vector<std::uint8_t> block = hopsweep::protocol::Pack(one);
  auto stale = Versioned<msg::ResultBatch>(msg::PROTOCOL_VERSION);  // unknown sweep
  stale.worker_id("injector");
  stale.sweep_id("no-such-sweep");
  stale.samples(block);
  results->write(&stale);
  auto bad = Versioned<msg::ResultBatch>(msg::PROTOCOL_VERSION);  // known sweep, samples not a block
  bad.worker_id("injector");
  bad.sweep_id(sweep_id);
  bad.samples({1, 2, 3, 4});
  results->write(&bad);
  auto foreign = Versioned<msg::ResultBatch>(msg::PROTOCOL_VERSION);  // known sweep, not its holder
  foreign.worker_id("injector");
  foreign.sweep_id(sweep_id);
  foreign.model_version(HOPSWEEP_MODEL_VERSION);
  foreign.samples(block);
  results->write(&foreign);
  auto out_of_range = Versioned<msg::ResultBatch>(msg::PROTOCOL_VERSION);
  out_of_range.worker_id("injector");
  out_of_range.sweep_id(sweep_id);
  out_of_range.model_version(HOPSWEEP_MODEL_VERSION);
  out_of_range.job(1ull << 40);
  out_of_range.samples(block);
  results->write(&out_of_range);

  auto old_request = Versioned<msg::WorkRequest>(0);
  old_request.worker_id("ghost");
  old_request.threads(1);
  requests->write(&old_request);
  auto nameless = Versioned<msg::WorkRequest>(msg::PROTOCOL_VERSION);
  requests->write(&nameless);

  auto garbage = Versioned<msg::ControlRequest>(msg::PROTOCOL_VERSION);
  garbage.client_id("injector");
  garbage.request_id("r1");
  garbage.command("frobnicate");
  controls->write(&garbage);
  auto bad_spec = Versioned<msg::ControlRequest>(msg::PROTOCOL_VERSION);
  bad_spec.client_id("injector");
  bad_spec.request_id("r2");
  bad_spec.command("submit");
  bad_spec.argument("name = [[[ not toml");
  controls->write(&bad_spec);
  auto bad_query = Versioned<msg::ControlRequest>(msg::PROTOCOL_VERSION);
  bad_query.client_id("injector");
  bad_query.request_id("r3");
  bad_query.command("query");
  bad_query.sweep_id(sweep_id);
  bad_query.argument("ehat < ; DROP TABLE samples");
  controls->write(&bad_query);

  int answered = 0;
  for (int i = 0; i < 200 && answered < 3; ++i) {
    msg::ControlReply reply;
    fdds::SampleInfo info;
    while (replies->take_next_sample(&reply, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || reply.client_id() != "injector") continue;
      std::printf("reply %s ok=%d error=%s\n", reply.request_id().c_str(), reply.ok() ? 1 : 0,
                  reply.error().c_str());
      ++answered;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  results->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  requests->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  return answered == 3 ? 0 : 1;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool WriteAssignments(hdds::Participant& p, std::vector<msg::JobAssignment> messages) {
  auto* assignments = p.CreateWriter(p.TopicFor(hdds::kAssignmentTopic, new msg::JobAssignmentPubSubType()));
  if (!WaitMatched(assignments)) return false;
  for (msg::JobAssignment& m : messages) assignments->write(&m);
  return assignments->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)) ==
         ReturnCode_t::RETCODE_OK;
}

msg::JobAssignment Assignment(std::uint16_t version, const std::string& worker_id,
                              const std::string& sweep_id, std::uint64_t begin, std::uint64_t end,
                              const std::string& spec_text) {
  auto m = Versioned<msg::JobAssignment>(version);
  m.worker_id(worker_id);
  m.sweep_id(sweep_id);
  m.begin(begin);
  m.end(end);
  m.spec_toml(spec_text);
  return m;
}

int InjectWorker(hdds::Participant& p, const std::string& worker_id, const std::string& spec_path) {
  const std::string spec = ReadFile(spec_path);
  // Each would be computed, and its results would reach the coordinator as results of an
  // unknown sweep, if the worker did not drop it.
  auto wrong = Assignment(7, worker_id, "forged-version", 0, 10, spec);
  auto empty = Assignment(msg::PROTOCOL_VERSION, worker_id, "forged-empty", 5, 5, spec);
  empty.offsets({0, 1, 2});  // points of a range that has none
  auto garbage = Assignment(msg::PROTOCOL_VERSION, worker_id, "garbage", 0, 3, "this is = = not a spec");
  return WriteAssignments(p, {wrong, empty, garbage}) ? 0 : 1;
}

int InjectAssignment(hdds::Participant& p, const std::string& worker_id, const std::string& spec_path,
                     const std::string& sweep_id) {
  return WriteAssignments(p, {Assignment(msg::PROTOCOL_VERSION, worker_id, sweep_id, 0, 10,
                                         ReadFile(spec_path))}) ? 0 : 1;
}

int InjectSubmit(hdds::Participant& p, const std::string& spec_path) {
  auto* controls = p.CreateWriter(p.TopicFor(hdds::kControlRequestTopic, new msg::ControlRequestPubSubType()));
  auto* replies = p.CreateReader(p.TopicFor(hdds::kControlReplyTopic, new msg::ControlReplyPubSubType()));
  if (!WaitMatched(controls)) return 1;
  auto request = Versioned<msg::ControlRequest>(msg::PROTOCOL_VERSION);
  // A client id of this process alone: the coordinator answers a repeated (client, request)
  // pair from its cache, so a fixed id would get an earlier run's answer.
  const std::string client_id = "injector-" + std::to_string(getpid());
  request.client_id(client_id);
  request.request_id("submit");
  request.command("submit");
  request.sweep_id(spec_path);  // the source its errors name, as `hopsweep submit` sends it
  request.argument(ReadFile(spec_path));
  // Sent again every second until answered, as the CLI does: a reply written before the
  // coordinator's writer matched our reader is lost.
  for (int i = 0; i < 2 * hopsweep::inject::MatchTries(); ++i) {
    if (i % 20 == 0) controls->write(&request);
    msg::ControlReply reply;
    fdds::SampleInfo info;
    while (replies->take_next_sample(&reply, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || reply.client_id() != client_id) continue;
      std::printf("reply ok=%d error=%s body=%s\n", reply.ok() ? 1 : 0, reply.error().c_str(),
                  reply.body().c_str());
      return 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  const bool one_argument = mode == "coordinator" || mode == "submit" || mode == "cancel" || mode == "results" ||
                            mode == "progress" || mode == "listen" || mode == "take-and-crash";
  const bool usable = (one_argument && argc == 3) ||
                      ((mode == "worker" || mode == "forge-point0" || mode == "forge" || mode == "hoard") && argc == 4) ||
                      ((mode == "assign" || mode == "claim-crashes") && argc == 5) ||
                      (mode == "control" && (argc == 5 || argc == 6));
  if (!usable) {
    std::fprintf(stderr,
                 "usage: %s coordinator SWEEP_ID | worker WORKER_ID SPEC | assign WORKER_ID SPEC SWEEP_ID | "
                 "submit SPEC | cancel SWEEP_ID | results SWEEP_ID | progress SWEEP_ID | listen SECONDS | "
                 "take-and-crash WORKER_ID | forge-point0 SWEEP_ID SPEC | forge VICTIM SECONDS | hoard ID SECONDS | "
                 "claim-crashes SWEEP_ID JOBS ID1,ID2,... | control COMMAND CLIENT_ID REQUEST_ID [ARGUMENT]\n",
                 argv[0]);
    return 2;
  }
  try {
    hdds::Participant participant(hdds::DdsConfig{}, "hopsweep-inject");
    if (mode == "coordinator") return InjectCoordinator(participant, argv[2]);
    if (mode == "worker") return InjectWorker(participant, argv[2], argv[3]);
    if (mode == "assign") return InjectAssignment(participant, argv[2], argv[3], argv[4]);
    if (mode == "cancel") return hopsweep::inject::InjectCancel(participant, argv[2]);
    if (mode == "results") return hopsweep::inject::InjectResults(participant, argv[2]);
    if (mode == "progress") return hopsweep::inject::InjectProgress(participant, argv[2]);
    if (mode == "listen") return hopsweep::inject::Listen(participant, std::atof(argv[2]));
    if (mode == "control") {
      return hopsweep::inject::InjectControl(participant, argv[2], argv[3], argv[4], argc == 6 ? argv[5] : "");
    }
    if (mode == "take-and-crash") return hopsweep::inject::TakeAndCrash(participant, argv[2]);
    if (mode == "forge-point0") return hopsweep::inject::ForgePointZero(participant, argv[2], argv[3]);
    if (mode == "forge") return hopsweep::inject::ForgeResults(participant, argv[2], std::atof(argv[3]));
    if (mode == "hoard") return hopsweep::inject::Hoard(participant, argv[2], std::atof(argv[3]));
    if (mode == "claim-crashes") {
      return hopsweep::inject::ClaimCrashes(participant, argv[2], std::strtoull(argv[3], nullptr, 10), argv[4]);
    }
    return InjectSubmit(participant, argv[2]);
  } catch (const hdds::DdsError& e) {
    std::printf("refused locally: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::printf("error: %s\n", e.what());
    return 2;
  }
}
