#include "worker/worker_node.h"

#include <cmath>
#include <chrono>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <random>
#include <unistd.h>

#include "idl/hopsweepPubSubTypes.h"
#include "idl/topics.h"
#include "core/spec/spec_error.h"
#include "idl/wire.h"
#include "worker/crash_journal.h"
#include "worker/job_runner.h"

namespace hopsweep::worker {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// Up to 30 s (300 x 100 ms) for a coordinator to match before a result batch is written; 2 s
// once told to stop, so a worker whose coordinator has gone for good (the end of `hopsweep
// run`) still exits promptly. Results not written are the coordinator's lease to re-issue.
constexpr int kMatchWaitSteps = 300;
constexpr int kMatchWaitStepsStopping = 20;
double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string HostName() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

std::string DefaultWorkerId(const std::string& host) {
  std::mt19937 rng(std::random_device{}());
  char suffix[8];
  std::snprintf(suffix, sizeof suffix, "%04x", static_cast<unsigned>(rng() & 0xffff));
  return host + "-" + std::to_string(getpid()) + "-" + suffix;
}

WorkerOptions Completed(WorkerOptions options) {
  if (options.threads < 1) options.threads = 1;
  if (options.worker_id.empty()) options.worker_id = DefaultWorkerId(HostName());
  // On a secured domain a worker's id carries its identity's name: the coordinator refuses any
  // other (dds::WorkerIdBelongsTo).
  const dds::DdsConfig resolved = dds::ResolveConfig(options.dds);
  if (!resolved.identity.empty()) {
    options.worker_id = dds::WorkerIdFor(options.worker_id, dds::LoadIdentity(resolved.identity));
  }
  return options;
}

// A crash's record, and the test hook that causes one, are armed only when asked for.
void ArmCrashJournal(const WorkerOptions& options, WorkerCore& core) {
  if (options.crash_journal.empty()) return;
  if (std::optional<protocol::JobRef> crashed = TakeCrashRecord(options.crash_journal)) {
    std::fprintf(stderr, "hopsweep-worker %s: the previous run crashed computing job %llu of %s (attempt %u): reporting it\n",
                 options.worker_id.c_str(), static_cast<unsigned long long>(crashed->job), crashed->sweep_id.c_str(),
                 crashed->attempt);
    core.ReportCrash(std::move(*crashed));
  }
  InstallCrashJournal(options.crash_journal);
}

}  // namespace

// Listeners only decode and hand over to the node.
class WorkerNode::AssignmentListener : public fdds::DataReaderListener {
 public:
  explicit AssignmentListener(WorkerNode& node) : node_(node) {}
  void on_data_available(fdds::DataReader* reader) override {
    msg::JobAssignment m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || !node_.FromCoordinator(info)) continue;
      protocol::Assignment a;
      if (wire::Decode(m, a) != wire::Decoded::kOk) {
        std::lock_guard lock(node_.mutex_);
        node_.core_.CountIgnored();
        continue;
      }
      node_.OnAssignment(std::move(a), dds::ParticipantKey(info.sample_identity.writer_guid().guidPrefix));
    }
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) override {
    if (status.current_count_change > 0) node_.Wake();
  }

 private:
  WorkerNode& node_;
};

// The coordinator's progress names the sweeps that have ended (any state but running).
class WorkerNode::ProgressListener : public fdds::DataReaderListener {
 public:
  explicit ProgressListener(WorkerNode& node) : node_(node) {}
  void on_data_available(fdds::DataReader* reader) override {
    msg::Progress m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      protocol::Progress p;
      if (!info.valid_data || !node_.FromCoordinator(info)) continue;
      if (wire::Decode(m, p) != wire::Decoded::kOk) continue;
      const std::string source = dds::ParticipantKey(info.sample_identity.writer_guid().guidPrefix);
      node_.Heard(source);
      // A sweep's end is believed only from the coordinator this worker serves: anyone else's
      // "cancelled" would make it drop real work. An ended sweep that runs again was retried.
      if (protocol::HasEnded(p.state)) node_.OnSweepEnded(p.sweep_id, source);
      else node_.OnSweepRunning(p.sweep_id, source);
    }
  }

 private:
  WorkerNode& node_;
};

// A bound coordinator that leaves the domain (stopped, lost, restarting) unbinds the worker, so
// the next one it hears from is served.
class WorkerNode::DiscoveryListener : public fdds::DomainParticipantListener {
 public:
  explicit DiscoveryListener(WorkerNode& node) : node_(node) {}
  void on_participant_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status != Info::REMOVED_PARTICIPANT && info.status != Info::DROPPED_PARTICIPANT) return;
    std::lock_guard lock(node_.mutex_);
    node_.core_.Unbind(dds::ParticipantKey(info.info.m_guid.guidPrefix));
  }

 private:
  WorkerNode& node_;
};

// A coordinator that has just matched is asked for work at once: waiting for the next request
// period cost every fresh `hopsweep run` up to 0.2 s of both workers' time.
class WorkerNode::MatchListener : public fdds::DataWriterListener {
 public:
  explicit MatchListener(WorkerNode& node) : node_(node) {}
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) override {
    if (status.current_count_change <= 0) return;
    {
      std::lock_guard lock(node_.mutex_);
      node_.coordinator_seen_ = true;
      node_.core_.CoordinatorAppeared(Now());  // idle time counts from here
    }
    node_.Wake();
  }

 private:
  WorkerNode& node_;
};

// A new coordinator's results reader (a restart, or one that had lost this worker): the batches
// of the last few seconds are written again, for it may never have stored them.
class WorkerNode::ResultMatchListener : public fdds::DataWriterListener {
 public:
  explicit ResultMatchListener(WorkerNode& node) : node_(node) {}
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) override {
    if (status.current_count_change <= 0) return;
    node_.rematched_ = true;
    node_.Wake();
  }

 private:
  WorkerNode& node_;
};

WorkerNode::WorkerNode(WorkerOptions options)
    : options_(Completed(std::move(options))),
      info_{options_.worker_id, HostName(), HOPSWEEP_BUILD_VERSION, static_cast<std::uint32_t>(options_.threads)},
      core_(options_.worker_id, options_.threads, Now()) {
  assignment_listener_ = std::make_unique<AssignmentListener>(*this);
  match_listener_ = std::make_unique<MatchListener>(*this);
  result_match_listener_ = std::make_unique<ResultMatchListener>(*this);
  progress_listener_ = std::make_unique<ProgressListener>(*this);
  discovery_listener_ = std::make_unique<DiscoveryListener>(*this);
  ArmCrashJournal(options_, core_);
  // A neutral name: participant names travel in plain discovery even on a secured domain, and
  // the worker id holds the host name (docs/security.md, what an observer sees).
  participant_ = std::make_unique<dds::Participant>(options_.dds, "hopsweep-worker",
                                                    discovery_listener_.get());
  dds::Participant& p = *participant_;
  request_writer_ = p.CreateWriter(p.TopicFor(dds::kWorkRequestTopic, new msg::WorkRequestPubSubType()),
                                   match_listener_.get());
  result_writer_ = p.CreateWriter(p.TopicFor(dds::kResultTopic, new msg::ResultBatchPubSubType()),
                                  result_match_listener_.get());
  // Only this worker's assignments reach it (the filter runs on the writer side when it can).
  p.CreateReader(p.TopicFor(dds::kAssignmentTopic, new msg::JobAssignmentPubSubType()),
                 assignment_listener_.get(), "worker_id = %0", {"'" + options_.worker_id + "'"});
  p.CreateReader(p.TopicFor(dds::kProgressTopic, new msg::ProgressPubSubType()), progress_listener_.get());
  for (int i = 0; i < options_.threads; ++i) threads_.emplace_back([this] { ComputeLoop(); });
}

WorkerNode::~WorkerNode() {
  {
    std::lock_guard lock(mutex_);
    draining_ = true;
    core_.Stop(Now());
  }
  work_ready_.notify_all();
  for (std::thread& t : threads_) t.join();
  participant_->Close();  // before it is let go: the listeners use it
  participant_.reset();
}

std::uint64_t WorkerNode::ignored_messages() {
  std::lock_guard lock(mutex_);
  return core_.ignored();
}

bool WorkerNode::FromCoordinator(const fdds::SampleInfo& info) {
  if (!participant_->secured()) return true;
  const std::optional<dds::PeerIdentity> sender = participant_->SenderOf(info);
  if (sender && sender->role == protocol::Role::kCoordinator) return true;
  ++refused_;
  return false;
}

void WorkerNode::OnAssignment(protocol::Assignment assignment, std::string source) {
  {
    std::lock_guard lock(mutex_);
    coordinator_seen_ = true;
    const Admission admitted = core_.Admit(std::move(assignment), std::move(source), Now());
    if (admitted == Admission::kDropped) {
      sweeps_ended_ = core_.sweeps_ended();  // a running copy stops at its next point
      wake_ = true;                          // the freed capacity asks for other work
    }
    if (admitted != Admission::kQueued) {
      if (admitted == Admission::kDropped) job_done_.notify_all();
      return;
    }
  }
  work_ready_.notify_one();
}

void WorkerNode::OnSweepEnded(const std::string& sweep_id, const std::string& source) {
  std::size_t dropped = 0;
  {
    std::lock_guard lock(mutex_);
    if (!core_.FromBound(source)) {
      core_.CountIgnored();
      return;
    }
    if (core_.HasEnded(sweep_id)) return;  // heard already (it is repeated for ~5 s)
    dropped = core_.EndSweep(sweep_id, Now());
    sweeps_ended_ = core_.sweeps_ended();
    wake_ = true;  // the freed capacity asks for other work
  }
  job_done_.notify_all();
  if (dropped > 0) {
    std::fprintf(stderr, "hopsweep-worker %s: dropped %zu queued job(s) of %s: the sweep has ended\n",
                 options_.worker_id.c_str(), dropped, sweep_id.c_str());
  }
}

void WorkerNode::OnSweepRunning(const std::string& sweep_id, const std::string& source) {
  std::lock_guard lock(mutex_);
  if (core_.FromBound(source)) core_.ReopenSweep(sweep_id);
}

void WorkerNode::Heard(const std::string& source) {
  std::lock_guard lock(mutex_);
  core_.Heard(source, Now());
}

bool WorkerNode::Stopped(const protocol::JobRef& job) {
  std::lock_guard lock(mutex_);
  return core_.Stopped(job);
}

std::shared_ptr<const spec::SweepSpec> WorkerNode::SpecFor(const protocol::Assignment& a) {
  std::lock_guard lock(mutex_);
  auto it = specs_.find(a.sweep_id);
  if (it != specs_.end()) {
    core_.NoteSpec(a.sweep_id);  // used again: kept longest
    return it->second;
  }
  // Parsed once per sweep; limits are the coordinator's business, so none apply here.
  // A spec bigger than any a coordinator accepts is refused before it is parsed, and parsing
  // itself refuses an axis or grid beyond the caps before allocating it.
  if (a.spec_text.size() > spec::kMaxSpecBytes) {
    throw spec::SpecError(a.sweep_id, 0, "spec", std::to_string(a.spec_text.size()) + " bytes",
                          "larger than " + std::to_string(spec::kMaxSpecBytes) + " bytes");
  }
  auto spec = std::make_shared<const spec::SweepSpec>(spec::ParseSpec(a.spec_text, a.sweep_id, {}));
  specs_[a.sweep_id] = spec;
  for (const std::string& forgotten : core_.NoteSpec(a.sweep_id)) specs_.erase(forgotten);
  return spec;
}

void WorkerNode::ComputeLoop() {
  model::Workspace workspace;  // one SUNContext per thread, for the thread's lifetime
  // One message per thread, reused: its sample records keep their allocations between jobs.
  msg::ResultBatch message;
  for (;;) {
    std::optional<HeldJob> job;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return core_.queued() > 0 || draining_; });
      job = core_.StartNext();
      if (!job) return;  // draining, nothing left
    }
    Compute(*job, workspace, message);
    {
      std::lock_guard lock(mutex_);
      core_.Finish(*job, Now());
      wake_ = true;  // ask for the next job now
    }
    job_done_.notify_all();
  }
}

namespace {

// The first finite non-zero output of the batch, changed by a relative 1e-9 (options.test_lie).
void Lie(protocol::SampleColumns& samples) {
  for (double& v : samples.values) {
    if (std::isfinite(v) && v != 0.0) {
      v *= 1.0 + 1e-9;
      return;
    }
  }
}

}  // namespace

void WorkerNode::Compute(const HeldJob& held, model::Workspace& workspace, msg::ResultBatch& message) {
  const protocol::Assignment& a = held.assignment;
  bool stopped = false;  // the sweep ended, or the job was dropped, while it ran
  std::uint64_t ends_seen = UINT64_MAX;  // looked up at the first point, then on a change
  const protocol::JobRef ref{a.sweep_id, a.job, a.attempt};
  auto sweep_ended = [&] {
    const std::uint64_t ends = sweeps_ended_.load(std::memory_order_relaxed);
    if (ends == ends_seen) return false;
    ends_seen = ends;
    return stopped = Stopped(ref);
  };
  const CrashGuard guard(ref);
  if (options_.test_crash_on_job && a.job == *options_.test_crash_on_job) std::abort();
  try {
    const auto spec = SpecFor(a);
    auto sink = [&](protocol::SampleColumns&& samples, std::vector<protocol::SearchOutcome>&& optima, bool last) {
      if (options_.test_lie) Lie(samples);
      protocol::ResultBatch batch{info_,   HOPSWEEP_MODEL_VERSION, a.sweep_id,          a.job, a.attempt,
                                  a.begin, last,                   protocol::Pack(samples), std::move(optima)};
      wire::Encode(std::move(batch), message);
      Deliver(message);
    };
    RunJob(*spec, a.begin, std::min(a.end, a.begin + spec->total_points), a.offsets, workspace, sink, sweep_ended);
  } catch (const TransientFailure& e) {
    std::fprintf(stderr, "hopsweep-worker %s: job %llu of %s handed back after a failure that is not physics: %s\n",
                 options_.worker_id.c_str(), static_cast<unsigned long long>(a.job), a.sweep_id.c_str(), e.what());
  } catch (const std::exception& e) {
    // A spec this build cannot read: the job is left to the coordinator's lease.
    std::fprintf(stderr, "hopsweep-worker: skipped job %llu of %s: %s\n", static_cast<unsigned long long>(a.job),
                 a.sweep_id.c_str(), e.what());
  }
  if (stopped) {
    std::fprintf(stderr, "hopsweep-worker %s: stopped job %llu of %s: the sweep has ended or the job is done\n",
                 options_.worker_id.c_str(), static_cast<unsigned long long>(a.job), a.sweep_id.c_str());
  }
}

void WorkerNode::Deliver(msg::ResultBatch& message) {
  // Written again until a coordinator has acknowledged it: one that was killed or paused past
  // its lease while the batch was on its way never stores it, and a reliable volatile writer
  // does not give it to the coordinator that replaces it. The first rewrite goes out as soon as
  // a new coordinator's reader matches (a restart), else after kRewriteAfterS without an
  // acknowledgement (the coordinator dropped this worker for a while and matched it again). The
  // scheduler stores each point once, so a rewrite of a batch that did arrive changes nothing.
  using namespace std::chrono;
  constexpr double kRewriteAfterS = 3.0;
  constexpr int kMaxWrites = 10;  // ~30 s, as WaitForCoordinator: then the lease re-issues it
  for (int writes = 0; writes < kMaxWrites; ++writes) {
    {
      std::lock_guard lock(mutex_);
      if (stop_ && writes > 0) return;  // stopping: one write, so the worker exits promptly
    }
    WaitForCoordinator();
    fdds::PublicationMatchedStatus before;
    result_writer_->get_publication_matched_status(before);
    message.rewritten(writes > 0);
    result_writer_->write(&message);
    const auto written = steady_clock::now();
    for (;;) {
      const bool acked =
          result_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 200000000)) == ReturnCode_t::RETCODE_OK;
      fdds::PublicationMatchedStatus now;
      result_writer_->get_publication_matched_status(now);
      const int left = (now.total_count - now.current_count) - (before.total_count - before.current_count);
      if (acked && left == 0 && now.current_count > 0) {  // every reader it went to has it
        KeepRecent(message);
        return;
      }
      if (acked && now.total_count == before.total_count && left > 0) break;  // its reader left
      if (now.total_count > before.total_count) break;  // a new coordinator: write it again
      if (duration<double>(steady_clock::now() - written).count() > kRewriteAfterS) break;
    }
  }
}

void WorkerNode::KeepRecent(const msg::ResultBatch& message) {
  // Acknowledged is not stored: a coordinator killed within its commit interval (0.25 s) loses
  // the batches it had not committed. Those of the last kKeepRecentS are kept, and written again
  // to the coordinator that matches next (RewriteRecent); the scheduler stores each point once.
  const double now = Now();
  std::lock_guard lock(recent_mutex_);
  while (!recent_.empty() && (recent_.front().first < now - kKeepRecentS || recent_.size() >= kKeepRecentMax)) {
    recent_.pop_front();
  }
  recent_.emplace_back(now, message);
}

void WorkerNode::RewriteRecent() {
  // Only those acknowledged since shortly before the last coordinator was last heard (its
  // progress comes every 0.5 s): older ones were committed before it went.
  double since = 0;
  {
    std::lock_guard lock(mutex_);
    since = core_.bound_heard() - 2 * kProgressPeriodS;
  }
  std::deque<std::pair<double, msg::ResultBatch>> recent;
  {
    std::lock_guard lock(recent_mutex_);
    for (const auto& entry : recent_) {
      if (entry.first >= since) recent.push_back(entry);
    }
  }
  for (auto& [at, message] : recent) {
    message.rewritten(true);
    result_writer_->write(&message);
  }
}

void WorkerNode::WaitForCoordinator() {
  // Results computed while no coordinator is matched (it restarts, or we were paused and lost
  // each other) wait for it rather than vanish; bounded so shutdown never hangs.
  for (int i = 0; i < kMatchWaitSteps; ++i) {
    fdds::PublicationMatchedStatus status;
    result_writer_->get_publication_matched_status(status);
    if (status.current_count > 0) return;
    {
      std::lock_guard lock(mutex_);
      if (stop_ && i >= kMatchWaitStepsStopping) return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

void WorkerNode::SendRequest() {
  protocol::WorkRequest r;
  {
    std::lock_guard lock(mutex_);
    r = core_.NextRequest(info_);
  }
  msg::WorkRequest m;
  wire::Encode(r, m);
  request_writer_->write(&m);
}

void WorkerNode::Wake() {
  {
    std::lock_guard lock(mutex_);
    wake_ = true;
  }
  job_done_.notify_all();
}

void WorkerNode::Stop() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  job_done_.notify_all();
}

bool WorkerNode::IdleTooLong(double now) const {
  // Idle time counts only once a coordinator has been seen: a worker started before its
  // coordinator waits for it.
  return options_.exit_when_idle_s > 0 && coordinator_seen_ && !core_.busy() &&
         now - core_.idle_since() >= options_.exit_when_idle_s;
}

void WorkerNode::Run() {
  const auto period = std::chrono::duration<double>(options_.request_period_s);
  std::unique_lock lock(mutex_);
  while (!stop_) {
    wake_ = false;
    lock.unlock();
    SendRequest();
    if (rematched_.exchange(false)) RewriteRecent();
    lock.lock();
    // Ask again as soon as a job finishes or a coordinator appears, or after the period.
    job_done_.wait_for(lock, period, [&] { return stop_ || wake_; });
    if (IdleTooLong(Now())) {
      std::fprintf(stderr, "hopsweep-worker %s: no job for %g s: exiting (--exit-when-idle)\n",
                   options_.worker_id.c_str(), options_.exit_when_idle_s);
      break;
    }
  }
  // Stopping: the queued jobs go back to the coordinator at once; the running ones are finished,
  // published and kept leased by the requests below (credits 0) until they are done.
  core_.Stop(Now());
  do {
    lock.unlock();
    SendRequest();
    lock.lock();
    job_done_.wait_for(lock, period, [&] { return !core_.busy(); });
  } while (core_.busy());
  lock.unlock();
  SendRequest();  // the last word: nothing held
  result_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  request_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
}

}  // namespace hopsweep::worker
