#include "client/remote/control_client.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <random>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#include "idl/hopsweepPubSubTypes.h"
#include "idl/topics.h"
#include "idl/wire.h"
#include "core/model/user_error.h"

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
      throw UserError(
          "no coordinator reachable on DDS domain " + std::to_string(participant_->domain_id()) +
          " within " + std::to_string(timeout_.count() / 1000.0).substr(0, 4) +
          " s (start hopsweep-coordinator with the same --domain and --dds-profile)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

ControlAnswer ControlClient::Request(protocol::ControlCommand command, const std::string& sweep_id,
                                     const std::string& argument) {
  WaitForCoordinator();
  const std::string request_id = client_id_ + "-" + std::to_string(next_request_++);
  msg::ControlRequest m;
  wire::Encode(protocol::ControlRequest{client_id_, request_id, command, sweep_id, argument}, m);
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
    msg::ControlReply m_reply;
    fdds::SampleInfo info;
    bool got = false;
    while (reply_reader_->take_next_sample(&m_reply, &info) == ReturnCode_t::RETCODE_OK) {
      protocol::ControlReply reply;
      if (!info.valid_data || wire::Decode(m_reply, reply) != wire::Decoded::kOk || reply.request_id != request_id) {
        continue;
      }
      got = got_any = true;
      if (!reply.ok) {
        answer.ok = false;
        answer.error = reply.error;
        return answer;
      }
      if (reply.last) last_chunk = reply.chunk;
      chunks[reply.chunk] = std::move(reply.body);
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
  throw UserError("the coordinator did not answer '" + std::string(protocol::Name(command)) + "' within " +
                           std::to_string(timeout_.count() / 1000) + " s");
}

std::optional<protocol::Progress> ControlClient::LatestProgress(const std::string& sweep_id) {
  std::optional<protocol::Progress> latest;
  msg::Progress m;
  fdds::SampleInfo info;
  while (progress_reader_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    protocol::Progress p;
    if (info.valid_data && wire::Decode(m, p) == wire::Decoded::kOk && p.sweep_id == sweep_id) latest = std::move(p);
  }
  return latest;
}

}  // namespace hopsweep::client
