// The injector's worker-like modes (inject_jobs.h): a worker that dies on the job it takes, and
// a stranger's result for point 0.

#include "tests/integration/inject_jobs.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <thread>

#include "core/model/sample_fields.h"
#include "core/protocol/sample_block.h"
#include "core/spec/sweep_spec.h"
#include "idl/hopsweepPubSubTypes.h"
#include "idl/topics.h"
#include "idl/wire.h"
#include "tests/integration/inject_roles.h"

namespace hopsweep::inject {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// How often the poison worker asks: as often as a real worker (WorkerOptions::request_period_s).
constexpr std::chrono::milliseconds kRequestPeriod(200);

}  // namespace

int TakeAndCrash(dds::Participant& p, const std::string& worker_id) {
  auto* requests = p.CreateWriter(p.TopicFor(dds::kWorkRequestTopic, new msg::WorkRequestPubSubType()));
  auto* assignments = p.CreateReader(p.TopicFor(dds::kAssignmentTopic, new msg::JobAssignmentPubSubType()));
  if (!WaitMatched(requests)) {
    std::printf("take-and-crash: no coordinator matched\n");
    return 1;
  }
  protocol::WorkRequest request;
  request.worker = {worker_id, "poison", "inject", 1};
  request.credits = 1;  // one job: when it dies it has run nothing else
  msg::WorkRequest m;
  wire::Encode(request, m);
  // Never reports a job received: the coordinator re-sends an assignment written before its
  // writer matched this reader, until one arrives.
  const int tries = MatchTries() * 50 / static_cast<int>(kRequestPeriod.count());
  for (int i = 0; i < tries; ++i) {
    requests->write(&m);
    std::this_thread::sleep_for(kRequestPeriod);
    msg::JobAssignment a;
    fdds::SampleInfo info;
    while (assignments->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || a.worker_id() != worker_id) continue;
      std::printf("take-and-crash: %s took job %llu of %s (attempt %u) and dies\n", worker_id.c_str(),
                  static_cast<unsigned long long>(a.job()), a.sweep_id().c_str(), a.attempt());
      std::fflush(stdout);
      std::_Exit(0);  // no hand-back, no goodbye: the coordinator learns of it from the DDS lease
    }
  }
  std::printf("take-and-crash: no job for %s\n", worker_id.c_str());
  return 1;
}

int ForgePointZero(dds::Participant& p, const std::string& sweep_id, const std::string& spec_path) {
  auto* results = p.CreateWriter(p.TopicFor(dds::kResultTopic, new msg::ResultBatchPubSubType()));
  const spec::SweepSpec spec = spec::LoadSpecFile(spec_path, {});
  protocol::SampleColumns samples;
  samples.Clear(model::SampleFields().size());
  samples.Append(0, spec::PointAt(spec, 0).gait.touchdown_angle_rad, model::SampleStatus::kOk,
                 protocol::SampleRole::kGridPoint, 1.0f, std::vector<double>(model::SampleFields().size(), 1.0), "");
  protocol::ResultBatch batch;
  batch.worker = {"forger", "nowhere", "inject", 0};
  batch.model_version = HOPSWEEP_MODEL_VERSION;
  batch.sweep_id = sweep_id;
  batch.last = true;
  batch.samples = protocol::Pack(samples);
  msg::ResultBatch m;
  wire::Encode(std::move(batch), m);
  if (!WaitMatched(results)) {
    std::printf("forge-point0: no reader matched\n");
    return 1;
  }
  results->write(&m);
  const bool acked = results->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)) == ReturnCode_t::RETCODE_OK;
  std::printf("forge-point0: written, %s\n", acked ? "acknowledged" : "not acknowledged");
  return acked ? 0 : 1;
}

}  // namespace hopsweep::inject
