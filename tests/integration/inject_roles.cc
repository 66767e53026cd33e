// The injector's modes for the secured-domain tests (tests/integration/secure_*_test.sh): each
// publishes a well-formed message of a kind its identity's role should never send, or listens
// as an intruder. The identity comes from $HOPSWEEP_IDENTITY (none: unsecured).

#include "tests/integration/inject_roles.h"

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <thread>
#include <unistd.h>

#include "core/model/sample_fields.h"
#include "core/protocol/sample_block.h"
#include "idl/hopsweepPubSubTypes.h"
#include "idl/topics.h"
#include "idl/wire.h"

namespace hopsweep::inject {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// Writes `message` once, waits for every matched reader to acknowledge it (5 s at most).
template <typename Message>
int WriteOne(fdds::DataWriter* writer, Message& message, const char* what) {
  if (!WaitMatched(writer)) {
    std::printf("%s: no reader matched\n", what);
    return 1;
  }
  writer->write(&message);
  const bool acked =
      writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)) == ReturnCode_t::RETCODE_OK;
  std::printf("%s: written, %s\n", what, acked ? "acknowledged" : "not acknowledged");
  return acked ? 0 : 1;
}

}  // namespace

int MatchTries() {
  const char* env = std::getenv("HOPSWEEP_INJECT_WAIT_S");
  const double seconds = env && *env ? std::atof(env) : 10.0;
  return std::max(1, static_cast<int>(seconds * 20));
}

bool WaitMatched(fdds::DataWriter* writer) {
  for (int i = 0; i < MatchTries(); ++i) {
    fdds::PublicationMatchedStatus status;
    writer->get_publication_matched_status(status);
    if (status.current_count > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

int InjectCancel(dds::Participant& p, const std::string& sweep_id) {
  auto* controls = p.CreateWriter(p.TopicFor(dds::kControlRequestTopic, new msg::ControlRequestPubSubType()));
  fdds::DataReader* replies = nullptr;
  try {
    replies = p.CreateReader(p.TopicFor(dds::kControlReplyTopic, new msg::ControlReplyPubSubType()));
  } catch (const dds::DdsError&) {
    // Its permissions do not allow reading replies: the request is still sent.
  }
  if (!WaitMatched(controls)) {
    std::printf("cancel: no coordinator matched\n");
    return 1;
  }
  const std::string client_id = "injector-" + std::to_string(getpid());
  msg::ControlRequest m;
  wire::Encode(protocol::ControlRequest{client_id, "cancel", protocol::ControlCommand::kCancel, sweep_id, ""}, m);
  // Sent again every second until answered, as the CLI does. A reader whose permissions do not
  // allow replies never hears one: then the request was delivered (acknowledged) and that is all.
  for (int i = 0; i < MatchTries(); ++i) {
    if (i % 20 == 0) controls->write(&m);
    msg::ControlReply reply;
    fdds::SampleInfo info;
    while (replies != nullptr && replies->take_next_sample(&reply, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || reply.client_id() != client_id) continue;
      std::printf("reply ok=%d error=%s\n", reply.ok() ? 1 : 0, reply.error().c_str());
      return 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const bool acked =
      controls->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0)) == ReturnCode_t::RETCODE_OK;
  std::printf("cancel: no reply (%s)\n", acked ? "acknowledged" : "not acknowledged");
  return 0;
}

int InjectResults(dds::Participant& p, const std::string& sweep_id) {
  auto* results = p.CreateWriter(p.TopicFor(dds::kResultTopic, new msg::ResultBatchPubSubType()));
  // Plausible, finite, and wrong: had the coordinator taken them, point 0 of job 0 would be
  // stored with e_hat = 1 and be reused by every later sweep.
  protocol::SampleColumns samples;
  samples.Clear(model::SampleFields().size());
  samples.Append(0, 0.2, model::SampleStatus::kOk, protocol::SampleRole::kGridPoint, 1.0f,
                 std::vector<double>(model::SampleFields().size(), 1.0), "");
  protocol::ResultBatch batch;
  batch.worker.id = "forger";
  batch.worker.host = "nowhere";
  batch.model_version = HOPSWEEP_MODEL_VERSION;
  batch.sweep_id = sweep_id;
  batch.last = true;
  batch.samples = protocol::Pack(samples);
  msg::ResultBatch m;
  wire::Encode(std::move(batch), m);
  return WriteOne(results, m, "results");
}

int InjectProgress(dds::Participant& p, const std::string& sweep_id) {
  auto* progress = p.CreateWriter(p.TopicFor(dds::kProgressTopic, new msg::ProgressPubSubType()));
  // "Cancelled": a worker that believed it would drop the sweep's jobs.
  protocol::Progress forged;
  forged.sweep_id = sweep_id;
  forged.name = "forged";
  forged.state = protocol::SweepState::kCancelled;
  msg::Progress m;
  wire::Encode(forged, m);
  return WriteOne(progress, m, "progress");
}

int Listen(dds::Participant& p, double seconds) {
  // Readers on the four topics a coordinator or worker writes, writers on the two a
  // coordinator reads (none on the same topic as a reader of its own, which would match it): an
  // intruder that discovered anything would count it here. Endpoints its own permissions refuse
  // are left out, so a real identity can listen too (the check that this one can fail).
  std::vector<fdds::DataReader*> readers;
  std::vector<fdds::DataWriter*> writers;
  // Each endpoint is left out if this identity's permissions refuse it.
  auto reader = [&](const char* topic, eprosima::fastdds::dds::TopicDataType* type) {
    try {
      readers.push_back(p.CreateReader(p.TopicFor(topic, type)));
    } catch (const dds::DdsError&) {
    }
  };
  auto writer = [&](const char* topic, eprosima::fastdds::dds::TopicDataType* type) {
    try {
      writers.push_back(p.CreateWriter(p.TopicFor(topic, type)));
    } catch (const dds::DdsError&) {
    }
  };
  reader(dds::kProgressTopic, new msg::ProgressPubSubType());
  reader(dds::kAssignmentTopic, new msg::JobAssignmentPubSubType());
  reader(dds::kControlReplyTopic, new msg::ControlReplyPubSubType());
  reader(dds::kResultTopic, new msg::ResultBatchPubSubType());
  writer(dds::kControlRequestTopic, new msg::ControlRequestPubSubType());
  writer(dds::kWorkRequestTopic, new msg::WorkRequestPubSubType());
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  int matched = 0;
  std::uint64_t samples = 0;
  for (fdds::DataReader* r : readers) {
    fdds::SubscriptionMatchedStatus status;
    r->get_subscription_matched_status(status);
    matched += status.total_count;
    samples += r->get_unread_count();
  }
  for (fdds::DataWriter* w : writers) {
    fdds::PublicationMatchedStatus status;
    w->get_publication_matched_status(status);
    matched += status.total_count;
  }
  std::printf("listen: %zu endpoints, matched %d, samples %llu\n", readers.size() + writers.size(), matched,
              static_cast<unsigned long long>(samples));
  return 0;
}

}  // namespace hopsweep::inject
