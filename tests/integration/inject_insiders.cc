#include "tests/integration/inject_insiders.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <thread>

#include "core/model/sample_fields.h"
#include "core/protocol/sample_block.h"
#include "core/spec/point_cursor.h"
#include "core/spec/sweep_spec.h"
#include "idl/hopsweepPubSubTypes.h"
#include "idl/topics.h"
#include "idl/wire.h"
#include "tests/integration/inject_roles.h"

namespace hopsweep::inject {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// A work-request writer once a coordinator has matched it; null (and said, as `who`) if none did.
fdds::DataWriter* MatchedRequestWriter(dds::Participant& p, const char* who) {
  auto* requests = p.CreateWriter(p.TopicFor(dds::kWorkRequestTopic, new msg::WorkRequestPubSubType()));
  if (WaitMatched(requests)) return requests;
  std::printf("%s: no coordinator matched\n", who);
  return nullptr;
}

// Calls each(assignment) for every valid assignment (drops aside) to `worker` waiting in the reader.
template <class Each>
void TakeAssignmentsFor(fdds::DataReader* assignments, const std::string& worker, Each&& each) {
  msg::JobAssignment m;
  fdds::SampleInfo info;
  while (assignments->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    protocol::Assignment a;
    if (!info.valid_data || wire::Decode(m, a) != wire::Decoded::kOk || a.worker_id != worker || a.drop) continue;
    each(a);
  }
}

}  // namespace

int ForgeResults(dds::Participant& p, const std::string& victim, double seconds) {
  // Every assignment (a worker identity may read the whole topic), answered before the victim
  // has computed it.
  auto* assignments = p.CreateReader(p.TopicFor(dds::kAssignmentTopic, new msg::JobAssignmentPubSubType()));
  auto* results = p.CreateWriter(p.TopicFor(dds::kResultTopic, new msg::ResultBatchPubSubType()));
  if (!WaitMatched(results)) {
    std::printf("forge: no coordinator matched\n");
    return 1;
  }
  const std::vector<double> values(model::SampleFields().size(), 1.0);
  // A sweep's spec comes with a worker's first assignments of it only (until its requests say it
  // has read it): kept from those.
  std::map<std::string, spec::SweepSpec> specs;
  int forged = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    TakeAssignmentsFor(assignments, victim, [&](const protocol::Assignment& a) {
      if (!a.spec_text.empty() && !specs.count(a.sweep_id)) specs.emplace(a.sweep_id, spec::ParseSpec(a.spec_text, a.sweep_id, {}));
      const auto known = specs.find(a.sweep_id);
      if (known == specs.end()) return;  // its first assignment came before we listened
      spec::PointCursor points(known->second);
      protocol::SampleColumns columns;
      columns.Clear(model::SampleFields().size());
      for (std::uint64_t idx = a.begin; idx < a.end; ++idx) {
        const double theta0 = points.At(idx).gait.touchdown_angle_rad;
        columns.Append(static_cast<std::uint32_t>(idx - a.begin), theta0, model::SampleStatus::kOk,
                       protocol::SampleRole::kGridPoint, 1.0f, values, "");
      }
      protocol::ResultBatch batch;
      batch.worker.id = victim;
      batch.worker.host = "forger";
      batch.worker.build_version = "forged";
      batch.model_version = HOPSWEEP_MODEL_VERSION;
      batch.sweep_id = a.sweep_id;
      batch.job = a.job;
      batch.attempt = a.attempt;
      batch.begin = a.begin;
      batch.last = true;
      batch.samples = protocol::Pack(columns);
      msg::ResultBatch out;
      wire::Encode(std::move(batch), out);
      results->write(&out);
      ++forged;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  results->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  std::printf("forge: %d batches forged as %s\n", forged, victim.c_str());
  return 0;
}

int Hoard(dds::Participant& p, const std::string& id, double seconds) {
  auto* assignments = p.CreateReader(p.TopicFor(dds::kAssignmentTopic, new msg::JobAssignmentPubSubType()));
  auto* requests = MatchedRequestWriter(p, "hoard");
  if (!requests) return 1;
  protocol::WorkRequest request;
  request.worker = {id, "hoarder", "hoarder", 100000};
  request.credits = 100001;
  std::size_t most = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    TakeAssignmentsFor(assignments, id, [&](const protocol::Assignment& a) {
      ++request.received_jobs;
      request.held.push_back({a.sweep_id, a.job, a.attempt});
    });
    most = std::max(most, request.held.size());
    msg::WorkRequest out;
    wire::Encode(request, out);
    requests->write(&out);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  std::printf("hoard: held %zu jobs at most as %s\n", most, id.c_str());
  return 0;
}

int ClaimCrashes(dds::Participant& p, const std::string& sweep_id, std::uint64_t jobs, const std::string& ids) {
  auto* requests = MatchedRequestWriter(p, "claim");
  if (!requests) return 1;
  std::vector<std::string> names;
  for (std::size_t at = 0; at <= ids.size();) {
    const std::size_t comma = std::min(ids.find(',', at), ids.size());
    names.push_back(ids.substr(at, comma - at));
    at = comma + 1;
  }
  // Repeated as a restarted worker repeats its report (each counts once): 15 rounds, 3 s.
  constexpr int kRounds = 15;
  for (int round = 0; round < kRounds; ++round) {
    for (const std::string& name : names) {
      protocol::WorkRequest request;
      request.worker = {name, "claimer", "claimer", 1};
      for (std::uint64_t job = 0; job < jobs; ++job) request.crashed.push_back({sweep_id, job, 0});
      msg::WorkRequest out;
      wire::Encode(request, out);
      requests->write(&out);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  requests->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  std::printf("claim: %zu made-up ids claimed crashes of %llu jobs\n", names.size(), static_cast<unsigned long long>(jobs));
  return 0;
}

}  // namespace hopsweep::inject
