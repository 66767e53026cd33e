#include "coordinator/dds_edge.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "idl/hopsweepPubSubTypes.h"
#include "idl/topics.h"
#include "idl/wire.h"

namespace hopsweep::coordinator {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using eprosima::fastrtps::types::ReturnCode_t;

std::string WriterParticipant(const fdds::SampleInfo& info) {
  return dds::ParticipantKey(info.sample_identity.writer_guid().guidPrefix);
}

using SenderCheck = bool (*)(const std::optional<dds::PeerIdentity>&);

bool FromWorker(const std::optional<dds::PeerIdentity>& sender) {
  return sender && sender->role == protocol::Role::kWorker;
}

// Control requests are checked once decoded (DdsEdge::Deliver), when the command is known.
bool FromAnyone(const std::optional<dds::PeerIdentity>&) { return true; }

bool ReadOnly(protocol::ControlCommand command) {
  return command == protocol::ControlCommand::kList || command == protocol::ControlCommand::kStatus ||
         command == protocol::ControlCommand::kQuery;
}

// Why a control request is refused, or empty when it may be carried out.
std::string ControlRefusal(const std::optional<dds::PeerIdentity>& sender, const ControlEvent& event) {
  if (!sender) return "refused: the sender's identity is unknown";
  const std::string who = "identity " + sender->subject;
  switch (sender->role) {
    case protocol::Role::kClient:
    case protocol::Role::kAdmin: return "";
    case protocol::Role::kViewer:
      if (event.unknown_command.empty() && ReadOnly(event.request.command)) return "";
      return "refused: " + who + " is a viewer: it may list, status and query only";
    case protocol::Role::kCoordinator:
    case protocol::Role::kWorker: break;
  }
  return "refused: " + who + " may not send control requests (only client, admin and viewer identities)";
}

}  // namespace

// All DDS callbacks in one place; each decodes into an Event and pushes it.
class DdsEdge::Listeners : public fdds::DomainParticipantListener {
 public:
  explicit Listeners(DdsEdge& edge) : work_requests(edge), results(edge), controls(edge), edge_(edge) {}

  void on_participant_discovery(fdds::DomainParticipant*, ParticipantDiscoveryInfo&& info) override {
    if (info.status == ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
        info.status == ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
      edge_.queue_.Push(ParticipantLostEvent{dds::ParticipantKey(info.info.m_guid.guidPrefix)});
    }
  }

  // Takes every sample of `reader` into the reused `message`; on a secured domain refuses (and
  // counts in `refused`) those whose sender `may_send` refuses, before decoding them; decodes
  // the rest into an Event made by `make`, counts what does not decode, and delivers the rest.
  template <typename Message, typename Event, typename Make>
  static void TakeAll(DdsEdge& edge, fdds::DataReader* reader, Message& message, SenderCheck may_send,
                      std::atomic<std::uint64_t>& refused, Make make) {
    fdds::SampleInfo info;
    const dds::Participant& participant = *edge.participant_;
    while (reader->take_next_sample(&message, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::optional<dds::PeerIdentity> sender = participant.SenderOf(info);
      if (edge.check_roles_ && participant.secured() && !may_send(sender)) { ++refused; continue; }
      Event event;
      const wire::Decoded decoded = make(message, event);
      if (decoded == wire::Decoded::kWrongVersion) { ++edge.wrong_version_; continue; }
      if (decoded == wire::Decoded::kMalformed) { ++edge.malformed_; continue; }
      event.participant = WriterParticipant(info);
      if constexpr (requires { event.sender; }) event.sender = sender;
      edge.Deliver(std::move(event));
    }
  }

  struct WorkRequests : fdds::DataReaderListener {
    explicit WorkRequests(DdsEdge& e) : edge(e) {}
    void on_data_available(fdds::DataReader* reader) override {
      msg::WorkRequest m;
      TakeAll<msg::WorkRequest, WorkRequestEvent>(edge, reader, m, FromWorker, edge.refused_work_requests_,
                                                  [](msg::WorkRequest& in, WorkRequestEvent& e) {
                                                    return wire::Decode(in, e.request);
                                                  });
    }
    DdsEdge& edge;
  } work_requests;

  struct Results : fdds::DataReaderListener {
    explicit Results(DdsEdge& e) : edge(e) {}
    void on_data_available(fdds::DataReader* reader) override {
      // Reused across calls: the sample records keep their allocations between batches.
      TakeAll<msg::ResultBatch, ResultEvent>(edge, reader, message, FromWorker, edge.refused_results_,
                                             [this](msg::ResultBatch& in, ResultEvent& e) {
                                               const wire::Decoded decoded = wire::Decode(in, e.batch);
                                               // Decode moved the samples out: the next batch is
                                               // read into a buffer the loop has finished with.
                                               if (in.samples().capacity() == 0) in.samples() = edge.buffers_.Take();
                                               return decoded;
                                             });
    }
    DdsEdge& edge;
    msg::ResultBatch message;
  } results;

  struct Controls : fdds::DataReaderListener {
    explicit Controls(DdsEdge& e) : edge(e) {}
    void on_data_available(fdds::DataReader* reader) override {
      msg::ControlRequest m;
      TakeAll<msg::ControlRequest, ControlEvent>(edge, reader, m, FromAnyone, edge.refused_controls_,
                                                 [](msg::ControlRequest& in, ControlEvent& e) {
        std::string command = in.command();
        const wire::Decoded decoded = wire::Decode(in, e.request);
        if (decoded != wire::Decoded::kUnknownCommand) return decoded;
        e.unknown_command = command.empty() ? "(none)" : command;  // answered with an error
        return wire::Decoded::kOk;
      });
    }
    DdsEdge& edge;
  } controls;

 private:
  DdsEdge& edge_;
};

DdsEdge::DdsEdge(const dds::DdsConfig& config, EventQueue& queue, bool check_sender_roles)
    : queue_(queue), check_roles_(check_sender_roles), listeners_(std::make_unique<Listeners>(*this)) {
  participant_ = std::make_unique<dds::Participant>(config, "hopsweep-coordinator", listeners_.get());
  dds::Participant& p = *participant_;
  assignment_writer_ = p.CreateWriter(p.TopicFor(dds::kAssignmentTopic, new msg::JobAssignmentPubSubType()));
  reply_writer_ = p.CreateWriter(p.TopicFor(dds::kControlReplyTopic, new msg::ControlReplyPubSubType()));
  progress_writer_ = p.CreateWriter(p.TopicFor(dds::kProgressTopic, new msg::ProgressPubSubType()));
  p.CreateReader(p.TopicFor(dds::kWorkRequestTopic, new msg::WorkRequestPubSubType()),
                 &listeners_->work_requests);
  p.CreateReader(p.TopicFor(dds::kResultTopic, new msg::ResultBatchPubSubType()), &listeners_->results);
  p.CreateReader(p.TopicFor(dds::kControlRequestTopic, new msg::ControlRequestPubSubType()),
                 &listeners_->controls);
}

// The participant (and with it every reader) goes first, so no callback outlives the
// listeners it calls; closed before it is let go, as the listeners use it.
DdsEdge::~DdsEdge() {
  participant_->Close();
  participant_.reset();
}

void DdsEdge::Deliver(WorkRequestEvent&& event) {
  if (check_roles_ && participant_->secured() &&
      !(event.sender && dds::WorkerIdBelongsTo(event.request.worker.id, *event.sender))) {
    ++refused_worker_ids_;
    return;
  }
  queue_.Push(std::move(event));
}

void DdsEdge::Deliver(ResultEvent&& event) {
  if (check_roles_ && participant_->secured() &&
      !(event.sender && dds::WorkerIdBelongsTo(event.batch.worker.id, *event.sender))) {
    ++refused_worker_ids_;
    buffers_.GiveBack(std::move(event.batch.samples));
    return;
  }
  queue_.Push(std::move(event));
}

void DdsEdge::Deliver(ControlEvent&& event) {
  if (check_roles_ && participant_->secured()) {
    // Refused here, on the listener's thread, so a refused request never reaches the loop
    // whatever the loop does; the reply writer is safe to use from any thread.
    const std::string refusal = ControlRefusal(event.sender, event);
    if (!refusal.empty()) {
      if (FirstRefusal(event)) ++refused_controls_;  // a resend is answered again, not counted again
      Reply({event.request.client_id, event.request.request_id, false, refusal, 0, true, ""});
      return;
    }
  }
  queue_.Push(std::move(event));
}

bool DdsEdge::FirstRefusal(const ControlEvent& event) {
  // Remembered per sender and request: a client resends until it hears back, and on a loaded
  // machine a secured reply can take longer than its 1 s resend interval.
  constexpr std::size_t kRemembered = 1024;
  std::string key = (event.sender ? event.sender->subject : std::string()) + '\n' + event.request.client_id + '\n' +
                    event.request.request_id;
  std::lock_guard lock(refused_mutex_);
  if (!refused_seen_.insert(key).second) return false;
  refused_order_.push_back(std::move(key));
  if (refused_order_.size() > kRemembered) {
    refused_seen_.erase(refused_order_.front());
    refused_order_.pop_front();
  }
  return true;
}

RoleRefusals DdsEdge::refusals() const {
  return {refused_work_requests_, refused_results_, refused_controls_, refused_worker_ids_,
          participant_->unauthenticated_participants()};
}

void DdsEdge::Assign(const protocol::Assignment& a) {
  msg::JobAssignment m;
  wire::Encode(a, m);
  assignment_writer_->write(&m);
}

void DdsEdge::Reply(const protocol::ControlReply& r) {
  msg::ControlReply m;
  wire::Encode(r, m);
  reply_writer_->write(&m);
}

void DdsEdge::PublishProgress(const protocol::Progress& p) {
  msg::Progress m;
  wire::Encode(p, m);
  progress_writer_->write(&m);
}

}  // namespace hopsweep::coordinator
