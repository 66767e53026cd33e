#include "coordinator/dds_edge.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "idl/hopsweepPubSubTypes.h"
#include "idl/topics.h"

namespace hopsweep::coordinator {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using eprosima::fastrtps::types::ReturnCode_t;

std::string WriterParticipant(const fdds::SampleInfo& info) {
  return dds::ParticipantKey(info.sample_identity.writer_guid().guidPrefix);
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

  struct WorkRequests : fdds::DataReaderListener {
    explicit WorkRequests(DdsEdge& e) : edge(e) {}
    void on_data_available(fdds::DataReader* reader) override {
      msg::WorkRequest m;
      fdds::SampleInfo info;
      while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        if (m.protocol_version() != msg::PROTOCOL_VERSION) { ++edge.wrong_version_; continue; }
        if (m.worker_id().empty() || m.threads() == 0) { ++edge.malformed_; continue; }
        edge.queue_.Push(WorkRequestEvent{{m.worker_id(), m.host(), m.build_version(), m.threads()},
                                          m.credits(), m.received_jobs(), WriterParticipant(info)});
      }
    }
    DdsEdge& edge;
  } work_requests;

  struct Results : fdds::DataReaderListener {
    explicit Results(DdsEdge& e) : edge(e) {}
    void on_data_available(fdds::DataReader* reader) override {
      // Reused across calls: the generated constructors re-register every type, which costs
      // more than decoding the message, so SampleRecords are made once and decoded into.
      msg::ResultBatch& m = message;
      fdds::SampleInfo info;
      while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        if (m.protocol_version() != msg::PROTOCOL_VERSION) { ++edge.wrong_version_; continue; }
        ResultEvent e;
        e.participant = WriterParticipant(info);
        ResultBatchIn& b = e.batch;
        b.worker_id = m.worker_id();
        b.host = m.host();
        b.build_version = m.build_version();
        b.sweep_id = m.sweep_id();
        b.job = m.job();
        b.attempt = m.attempt();
        b.begin = m.begin();
        b.last = m.last();
        b.samples.reserve(m.samples().size());
        for (msg::SampleRecord& r : m.samples()) {  // moved out: the next take decodes anew
          b.samples.push_back({r.offset(), std::move(r.status()), std::move(r.message()),
                               std::move(r.values()), r.wall_time_us(), r.theta0_rad(),
                               static_cast<SampleRole>(r.role())});
        }
        for (const msg::OptimumRecord& o : m.optima()) {
          b.optima.push_back({o.offset(), o.status(), o.theta0_opt_rad(), o.theta0_unconstrained_rad(),
                              o.theta0_crit_rad(), o.motor_constraint_active(), o.on_scan_edge(),
                              o.samples()});
        }
        edge.queue_.Push(std::move(e));
      }
    }
    DdsEdge& edge;
    msg::ResultBatch message;
  } results;

  struct Controls : fdds::DataReaderListener {
    explicit Controls(DdsEdge& e) : edge(e) {}
    void on_data_available(fdds::DataReader* reader) override {
      msg::ControlRequest m;
      fdds::SampleInfo info;
      while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        if (m.protocol_version() != msg::PROTOCOL_VERSION) { ++edge.wrong_version_; continue; }
        edge.queue_.Push(ControlEvent{m.client_id(), m.request_id(), m.command(), m.sweep_id(),
                                      m.argument()});
      }
    }
    DdsEdge& edge;
  } controls;

 private:
  DdsEdge& edge_;
};

DdsEdge::DdsEdge(const dds::DdsConfig& config, EventQueue& queue)
    : queue_(queue), listeners_(std::make_unique<Listeners>(*this)) {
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
// listeners it calls.
DdsEdge::~DdsEdge() { participant_.reset(); }

void DdsEdge::Assign(const Assignment& a) {
  msg::JobAssignment m;
  m.protocol_version(msg::PROTOCOL_VERSION);
  m.worker_id(a.worker_id);
  m.sweep_id(a.sweep_id);
  m.job(a.job);
  m.attempt(a.attempt);
  m.begin(a.begin);
  m.end(a.end);
  m.offsets(a.offsets);
  m.spec_toml(a.spec_text);
  m.lease_ms(a.lease_ms);
  assignment_writer_->write(&m);
}

void DdsEdge::Reply(const ControlReplyOut& r) {
  msg::ControlReply m;
  m.protocol_version(msg::PROTOCOL_VERSION);
  m.client_id(r.client_id);
  m.request_id(r.request_id);
  m.ok(r.ok);
  m.error(r.error);
  m.chunk(r.chunk);
  m.last(r.last);
  m.body(r.body);
  reply_writer_->write(&m);
}

void DdsEdge::PublishProgress(const SweepProgress& p, std::uint32_t workers_alive) {
  msg::Progress m;
  m.protocol_version(msg::PROTOCOL_VERSION);
  m.sweep_id(p.id);
  m.name(p.name);
  m.state(p.state);
  m.total(p.total);
  m.done(p.done);
  m.failed(p.failed);
  m.duplicates(p.duplicates);
  m.quarantined_jobs(p.quarantined_jobs);
  m.workers_alive(workers_alive);
  m.samples_per_s(p.samples_per_s);
  m.eta_s(p.eta_s);
  m.message(p.message);
  progress_writer_->write(&m);
}

}  // namespace hopsweep::coordinator
