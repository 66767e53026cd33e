#include "client/remote/control_client.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <random>
#include <stdexcept>
#include <cstdio>
#include <thread>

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

// 128 bits from the system's random source, as 32 hex digits: unguessable, and saying nothing of
// the host or the process.
std::string Random128() {
  std::random_device source;
  char hex[33];
  for (int i = 0; i < 4; ++i) std::snprintf(hex + 8 * i, 9, "%08x", static_cast<unsigned>(source()));
  return std::string(hex, 32);
}

}  // namespace

ControlClient::ControlClient(const dds::DdsConfig& config, std::chrono::milliseconds timeout)
    : timeout_(timeout), client_id_("client-" + Random128()) {
  // A neutral name: participant names travel in plain discovery even on a secured domain.
  participant_ = std::make_unique<dds::Participant>(config, "hopsweep-client");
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
  const std::string request_id = Random128();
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
      if (!info.valid_data || wire::Decode(m_reply, reply) != wire::Decoded::kOk || reply.request_id != request_id ||
          !FromBoundCoordinator(info)) {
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

bool ControlClient::FromBoundCoordinator(const fdds::SampleInfo& info) {
  if (participant_->secured()) {
    const std::optional<dds::PeerIdentity> sender = participant_->SenderOf(info);
    if (!sender || sender->role != protocol::Role::kCoordinator) return false;
  }
  const eprosima::fastrtps::rtps::GuidPrefix_t prefix = info.sample_identity.writer_guid().guidPrefix;
  if (!coordinator_) coordinator_ = prefix;
  return *coordinator_ == prefix;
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
