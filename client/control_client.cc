#include "client/control_client.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <random>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#include "idl/hopsweepPubSubTypes.h"
#include "client/command_error.h"
#include "idl/topics.h"

namespace hopsweep::client {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

constexpr auto kResendPeriod = std::chrono::milliseconds(1000);

std::string NewClientId() {
  std::mt19937 rng(std::random_device{}());
  return "client-" + std::to_string(getpid()) + "-" + std::to_string(rng() % 100000);
}

}  // namespace

ControlClient::ControlClient(const dds::DdsConfig& config, std::chrono::milliseconds timeout)
    : timeout_(timeout), client_id_(NewClientId()) {
  participant_ = std::make_unique<dds::Participant>(config, "hopsweep " + client_id_);
  dds::Participant& p = *participant_;
  request_writer_ = p.CreateWriter(p.TopicFor(dds::kControlRequestTopic, new msg::ControlRequestPubSubType()));
  reply_reader_ = p.CreateReader(p.TopicFor(dds::kControlReplyTopic, new msg::ControlReplyPubSubType()),
                                 nullptr, "client_id = %0", {"'" + client_id_ + "'"});
  progress_reader_ = p.CreateReader(p.TopicFor(dds::kProgressTopic, new msg::ProgressPubSubType()));
}

ControlClient::~ControlClient() { participant_.reset(); }

void ControlClient::WaitForCoordinator() {
  const auto deadline = Clock::now() + timeout_;
  for (;;) {
    fdds::PublicationMatchedStatus pub;
    fdds::SubscriptionMatchedStatus sub;
    request_writer_->get_publication_matched_status(pub);
    reply_reader_->get_subscription_matched_status(sub);
    if (pub.current_count > 0 && sub.current_count > 0) return;
    if (Clock::now() > deadline) {
      throw CommandError(
          "no coordinator reachable on DDS domain " + std::to_string(participant_->domain_id()) +
          " within " + std::to_string(timeout_.count() / 1000.0).substr(0, 4) +
          " s (start hopsweep-coordinator with the same --domain and --dds-profile)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

ControlAnswer ControlClient::Request(const std::string& command, const std::string& sweep_id,
                                     const std::string& argument) {
  WaitForCoordinator();
  const std::string request_id = client_id_ + "-" + std::to_string(next_request_++);
  msg::ControlRequest m;
  m.protocol_version(msg::PROTOCOL_VERSION);
  m.client_id(client_id_);
  m.request_id(request_id);
  m.command(command);
  m.sweep_id(sweep_id);
  m.argument(argument);
  request_writer_->write(&m);

  ControlAnswer answer;
  std::map<std::uint32_t, std::string> chunks;
  std::optional<std::uint32_t> last_chunk;
  auto deadline = Clock::now() + timeout_;
  // Matching is not symmetric: our reader may know the coordinator's writer before that writer
  // knows our reader, and a reply sent in between is lost. So a request with no answer yet is
  // sent again (same request id; the coordinator answers a repeat from its reply cache).
  auto next_resend = Clock::now() + kResendPeriod;
  bool got_any = false;
  while (Clock::now() < deadline) {
    msg::ControlReply reply;
    fdds::SampleInfo info;
    bool got = false;
    while (reply_reader_->take_next_sample(&reply, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || reply.request_id() != request_id ||
          reply.protocol_version() != msg::PROTOCOL_VERSION) {
        continue;
      }
      got = got_any = true;
      if (!reply.ok()) {
        answer.ok = false;
        answer.error = reply.error();
        return answer;
      }
      chunks[reply.chunk()] = reply.body();
      if (reply.last()) last_chunk = reply.chunk();
    }
    if (last_chunk && chunks.size() == *last_chunk + 1) {
      answer.ok = true;
      for (auto& [n, body] : chunks) answer.bodies.push_back(std::move(body));
      return answer;
    }
    if (got) deadline = Clock::now() + timeout_;  // a streaming reply keeps the wait alive
    if (!got_any && Clock::now() > next_resend) {
      request_writer_->write(&m);
      next_resend = Clock::now() + kResendPeriod;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  throw CommandError("the coordinator did not answer '" + command + "' within " +
                           std::to_string(timeout_.count() / 1000) + " s");
}

std::optional<ProgressUpdate> ControlClient::LatestProgress(const std::string& sweep_id) {
  std::optional<ProgressUpdate> latest;
  msg::Progress m;
  fdds::SampleInfo info;
  while (progress_reader_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data || m.sweep_id() != sweep_id ||
        m.protocol_version() != msg::PROTOCOL_VERSION) {
      continue;
    }
    latest = ProgressUpdate{{m.sweep_id(), m.name(), m.state(), m.total(), m.done(), m.failed(),
                             m.duplicates(), m.quarantined_jobs(), m.samples_per_s(), m.eta_s(),
                             m.message()},
                            m.workers_alive()};
  }
  return latest;
}

}  // namespace hopsweep::client
