#include "coordinator/coordinator.h"

#include <future>
#include <optional>
#include <pthread.h>
#include <nlohmann/json.hpp>

#include "core/design/design_spec.h"
#include "core/protocol/control_bodies.h"
#include "core/spec/spec_error.h"
#include "core/spec/sweep_spec.h"
#include "core/store/sweep_json.h"
#include "core/store/where_filter.h"

namespace hopsweep::coordinator {
namespace {

// Rows per query reply message: ~1000 rows of ~60 columns is ~0.5 MB of JSON, well inside
// what one reliable DDS message carries; many small chunks would hit the message-rate limit.
constexpr std::size_t kQueryChunkRows = 1000;
// Answers kept for repeated requests; a client repeats within seconds, so a few hundred is ample.
constexpr std::size_t kReplyCacheSize = 256;
// Remote queries at once, and waiting: each holds a read connection and streams its rows.
constexpr std::size_t kQueryThreads = 2;
constexpr std::size_t kQueriesWaiting = 16;

}  // namespace

namespace {

// Who sent a control request: its certificate subject on a secured domain (the owner of what it
// submits), nobody in particular otherwise.
Requester RequesterOf(const ControlEvent& event) {
  if (!event.sender) return {};
  return {event.sender->subject, event.sender->role == protocol::Role::kAdmin};
}

}  // namespace

std::string Coordinator::RequestKey(const ControlEvent& event) const {
  const protocol::ControlRequest& c = event.request;
  // Unsecured (or the counterpart test program): the ids alone, as a sweep's stored request
  // always was; secured: the sender's subject first, so ids are only ever compared within one
  // identity's requests.
  const std::string ids = c.client_id + "/" + c.request_id;
  if (!options_.replies_per_sender || !event.sender) return ids;
  return event.sender->subject + "/" + ids;
}

double MonotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Coordinator::Coordinator(CoordinatorOptions options)
    : options_(std::move(options)), store_(options_.db_path, store::ResultsStore::Access::kWrite) {
  store_.SetCommitInterval(options_.commit_interval_s);
  edge_ = std::make_unique<DdsEdge>(options_.dds, queue_, options_.check_sender_roles);
  scheduler_ = std::make_unique<Scheduler>(store_, *edge_, options_.scheduler);
  scheduler_->Resume(MonotonicSeconds());
}

Coordinator::~Coordinator() {
  Stop();
  edge_.reset();  // no DDS callback may run once the scheduler is gone
}

void Coordinator::Start() {
  stop_ = false;
  queries_ = std::make_unique<QueryPool>(kQueryThreads, kQueriesWaiting);
  loop_ = std::thread([this] {
    pthread_setname_np(pthread_self(), "hopsweep-loop");  // visible in top -H and /proc
    Loop();
  });
}

void Coordinator::Stop() {
  stop_ = true;
  if (loop_.joinable()) loop_.join();
  queries_.reset();
}

SubmitResult Coordinator::Submit(const std::string& spec_text, const std::string& source) {
  auto promise = std::make_shared<std::promise<SubmitResult>>();
  auto future = promise->get_future();
  queue_.Push(CallEvent{[this, promise, spec_text, source] {
    promise->set_value(scheduler_->Submit(spec_text, source, MonotonicSeconds()));
  }});
  return future.get();
}

CoordinatorStatus Coordinator::Status() {
  auto promise = std::make_shared<std::promise<CoordinatorStatus>>();
  auto future = promise->get_future();
  queue_.Push(CallEvent{[this, promise] { promise->set_value(StatusOnLoop()); }});
  return future.get();
}

CoordinatorStatus Coordinator::StatusOnLoop() const {
  return {scheduler_->Progress(), scheduler_->Workers(MonotonicSeconds()), scheduler_->WorkersAlive(),
          scheduler_->counters(), edge_->wrong_version(), edge_->malformed()};
}

void Coordinator::Loop() {
  double last_tick = 0;
  while (!stop_) {
    std::optional<Event> event = queue_.Pop(std::chrono::milliseconds(50));
    const double now = MonotonicSeconds();
    if (event) {
      try {
        Handle(*event, now);
      } catch (const store::StoreError& e) {
        ReloadAfterStoreFailure(e.what(), now);
      } catch (const std::exception& e) {
        // A message that trips the scheduler must not take the process down.
        fprintf(stderr, "hopsweep-coordinator: event failed: %s\n", e.what());
      }
    }
    if (now - last_tick >= options_.tick_period_s) {
      try {
        scheduler_->Tick(now);
        store_.CommitIfDue();
      } catch (const store::StoreError& e) {
        ReloadAfterStoreFailure(e.what(), now);
      }
      last_tick = now;
    }
    if (now - last_progress_ >= options_.progress_period_s) PublishProgress(now);
  }
  PublishProgress(MonotonicSeconds());
  store_.Flush();
}

void Coordinator::ReloadAfterStoreFailure(const std::string& what, double now) {
  // A failed write rolled back results the scheduler had already counted, so its memory is no
  // longer the database's: start it again from the database, exactly as after a restart. Workers
  // keep asking; jobs whose points were lost are handed out again.
  fprintf(stderr, "hopsweep-coordinator: results store write failed (%s); reloading from the database\n",
          what.c_str());
  SchedulerOptions options = options_.scheduler;
  options.first_attempt = static_cast<std::uint32_t>(++reloads_) << 20;  // far above any re-issue count
  scheduler_ = std::make_unique<Scheduler>(store_, *edge_, options);
  scheduler_->Resume(now);
}

void Coordinator::Handle(Event& event, double now) {
  if (auto* e = std::get_if<WorkRequestEvent>(&event)) {
    // A worker id belongs to the participant that last used it. Another participant under a
    // known id is the worker started again (a participant lives as long as its process): the
    // predecessor's jobs died with it, and its participant's drop must not take the new one.
    auto [owner, added] = participant_of_worker_.try_emplace(e->request.worker.id, e->participant);
    if (!added && owner->second != e->participant) {
      if (auto old = workers_by_participant_.find(owner->second); old != workers_by_participant_.end()) {
        old->second.erase(e->request.worker.id);
      }
      owner->second = e->participant;
      scheduler_->OnWorkerLost(e->request.worker.id, now);
    }
    workers_by_participant_[e->participant].insert(e->request.worker.id);
    scheduler_->OnWorkRequest(e->request, now);
  } else if (auto* r = std::get_if<ResultEvent>(&event)) {
    scheduler_->OnResults(r->batch, now);
    edge_->GiveBack(std::move(r->batch.samples));
  } else if (auto* lost = std::get_if<ParticipantLostEvent>(&event)) {
    auto it = workers_by_participant_.find(lost->participant);
    if (it == workers_by_participant_.end()) return;
    for (const std::string& worker : it->second) {
      scheduler_->OnWorkerLost(worker, now);
      participant_of_worker_.erase(worker);
    }
    workers_by_participant_.erase(it);
  } else if (auto* c = std::get_if<ControlEvent>(&event)) {
    HandleControl(*c, now);
  } else if (auto* call = std::get_if<CallEvent>(&event)) {
    call->call();
  }
}

void Coordinator::HandleControl(const ControlEvent& event, double now) {
  const protocol::ControlRequest& c = event.request;
  // A repeated request (the client resends until it hears back) gets the same answer again and
  // is never carried out twice: a resent submit must not create a second sweep. A request is
  // known by its authenticated sender as well as its ids, which the sender chooses: another
  // identity sending the same ids first must not make this one's request look answered.
  const std::string cache_key = RequestKey(event);
  if (auto it = reply_cache_.find(cache_key); it != reply_cache_.end()) {
    edge_->Reply(it->second);
    return;
  }
  protocol::ControlReply reply{c.client_id, c.request_id, true, "", 0, true, ""};
  if (!event.unknown_command.empty()) {
    reply.ok = false;
    reply.error = "unknown command '" + event.unknown_command + "'";
  } else {
    switch (c.command) {
      case protocol::ControlCommand::kSubmit: AnswerSubmit(c, RequesterOf(event), cache_key, now, reply); break;
      case protocol::ControlCommand::kCancel:
        reply.ok = scheduler_->Cancel(c.sweep_id, RequesterOf(event), reply.error);
        if (reply.ok) PublishProgress(now);  // workers drop its jobs as soon as they hear
        break;
      case protocol::ControlCommand::kRetry: {
        const std::uint32_t retried = scheduler_->Retry(c.sweep_id, RequesterOf(event), now, reply.error);
        reply.ok = retried > 0;
        if (!reply.ok) break;
        reply.body = protocol::Json(protocol::RetryReply{c.sweep_id, retried}).dump();
        // Running again: announced at once (workers that heard it end take its jobs again), and
        // its next end is announced as any end is.
        finished_published_.erase(c.sweep_id);
        PublishProgress(now);
        break;
      }
      case protocol::ControlCommand::kList: {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const store::SweepRow& s : store_.Sweeps()) list.push_back(store::SweepToJson(s, store_.Counts(s.id)));
        reply.body = list.dump();
        break;
      }
      case protocol::ControlCommand::kStatus: AnswerStatus(c, reply); break;
      case protocol::ControlCommand::kRecordDesign: AnswerRecordDesign(c, reply); break;
      case protocol::ControlCommand::kQuery:
        // Streams from its own read-only connection so a large query never stalls scheduling.
        // A repeat runs it again; the client keeps each chunk once.
        if (queries_ && queries_->TryRun([this, c] { RunQuery(c); })) return;
        reply.ok = false;
        reply.error = "the coordinator is busy with " + std::to_string(kQueriesWaiting) + " queries: try again";
        edge_->Reply(reply);  // not cached: a later resend may find room
        return;
    }
  }
  reply_cache_[cache_key] = reply;
  reply_order_.push_back(cache_key);
  if (reply_order_.size() > kReplyCacheSize) {
    reply_cache_.erase(reply_order_.front());
    reply_order_.pop_front();
  }
  edge_->Reply(reply);
}

void Coordinator::AnswerSubmit(const protocol::ControlRequest& c, const Requester& owner,
                               const std::string& request_key, double now, protocol::ControlReply& reply) {
  // The request's ids are stored with the sweep: a resend, even across a restart, is answered
  // with the sweep it created.
  if (const std::optional<std::string> refusal = SubmitQuotaRefusal(c, owner, request_key)) {
    reply.ok = false;
    reply.error = *refusal;
    return;
  }
  const SubmitResult r = scheduler_->Submit(c.argument, c.sweep_id.empty() ? "spec" : c.sweep_id, now, owner,
                                            request_key);
  reply.ok = r.ok;
  reply.error = r.error;
  reply.body = protocol::Json(protocol::SubmitReply{r.sweep_id, r.total, r.jobs}).dump();
}

std::optional<std::string> Coordinator::SubmitQuotaRefusal(const protocol::ControlRequest& c, const Requester& owner,
                                                           const std::string& request_key) {
  const Quotas& q = options_.quotas;
  if (q.max_running_sweeps == 0 && q.max_queued_points == 0) return std::nullopt;
  // A resend of a submit already carried out (even before a restart) is answered with its
  // sweep, whatever the quotas say now: that sweep is already counted.
  for (const store::SweepRow& row : store_.Sweeps()) {
    if (row.request == request_key) return std::nullopt;
  }
  std::uint64_t points = 0;
  try {
    points = spec::ParseSpec(c.argument, c.sweep_id.empty() ? "spec" : c.sweep_id, options_.scheduler.limits).total_points;
  } catch (const spec::SpecError&) {
    return std::nullopt;  // the scheduler's own parse refuses it, with the same message as always
  }
  return QuotaRefusal(q, owner.subject, points, StatusOnLoop().sweeps);
}

void Coordinator::AnswerRecordDesign(const protocol::ControlRequest& c, protocol::ControlReply& reply) {
  try {
    const design::DesignSpec spec =
        design::ParseDesignSpec(c.argument, c.sweep_id.empty() ? "design" : c.sweep_id, options_.scheduler.limits);
    const std::string id = design::DesignId(spec.base.text);
    store_.RecordDesign({id, spec.base.name, spec.base.text, 0});  // again: ignored (the same id)
    reply.body = protocol::Json(protocol::DesignReply{id}).dump();
  } catch (const spec::SpecError& e) {
    reply.ok = false;
    reply.error = e.what();
  }
}

void Coordinator::AnswerStatus(const protocol::ControlRequest& c, protocol::ControlReply& reply) {
  const CoordinatorStatus status = StatusOnLoop();
  protocol::StatusReply body;
  body.workers_alive = status.workers_alive;
  for (const protocol::Progress& p : status.sweeps) {
    if (c.sweep_id.empty() || p.sweep_id == c.sweep_id) body.sweeps.push_back(p);
  }
  if (!c.sweep_id.empty() && body.sweeps.empty() && !store_.Sweep(c.sweep_id)) {
    reply.ok = false;
    reply.error = "unknown sweep id " + c.sweep_id;
  }
  const SchedulerCounters& n = status.counters;
  body.ignored_messages = {status.wrong_version, status.malformed_messages + n.malformed, n.stale, n.not_holder,
                           n.wrong_model};
  body.duplicates = n.duplicates;
  body.rewritten_samples = n.rewritten;
  body.refused_samples = n.refused_samples;
  body.reissued_jobs = n.reissued;
  body.reused_points = n.reused;
  body.resent_assignments = n.resent;
  body.released_jobs = n.released;
  body.adopted_jobs = n.adopted;
  body.earlier_holder_batches = n.earlier_holder;
  body.dropped_jobs = n.dropped;
  body.crash_reports = n.crash_reports;
  body.verified_jobs = n.verified;
  body.verify_mismatches = n.verify_mismatches;
  body.verify_samples = n.verify_samples;
  const RoleRefusals refused = edge_->refusals();  // secured domains only (else all 0)
  body.refused_messages = {refused.work_requests, refused.results, refused.controls, refused.foreign_worker_ids};
  body.unauthenticated_participants = refused.unauthenticated_participants;
  for (const WorkerStatus& w : status.workers) {
    body.workers.push_back({w.info.id, w.info.host, w.info.threads, w.info.build_version, w.samples_per_s,
                            w.last_seen_s, w.held_jobs});
  }
  reply.body = protocol::Json(body).dump();
}

void Coordinator::RunQuery(protocol::ControlRequest c) {
  protocol::ControlReply reply{c.client_id, c.request_id, true, "", 0, false, ""};
  try {
    store::ResultsStore reader(options_.db_path, store::ResultsStore::Access::kRead);
    if (!reader.Sweep(c.sweep_id)) throw std::runtime_error("unknown sweep id " + c.sweep_id);
    const store::SqlFilter filter = store::CompileFilter(c.argument, store::ResultsStore::QueryColumns());
    reply.body = protocol::Json(protocol::QueryHeader{store::ResultsStore::QueryColumns()}).dump();
    edge_->Reply(reply);
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    auto flush = [&](bool last) {
      ++reply.chunk;
      reply.last = last;
      reply.body = nlohmann::ordered_json{{"rows", rows}}.dump();
      edge_->Reply(reply);
      rows = nlohmann::ordered_json::array();
    };
    reader.Query(c.sweep_id, filter, [&](const std::vector<store::ResultsStore::Cell>& cells) {
      nlohmann::ordered_json row = nlohmann::ordered_json::array();
      for (const auto& cell : cells) row.push_back(store::CellToJson(cell));
      rows.push_back(std::move(row));
      if (rows.size() >= kQueryChunkRows) flush(false);
    });
    flush(true);
  } catch (const std::exception& e) {
    reply.ok = false;
    reply.last = true;
    reply.error = e.what();
    reply.body.clear();
    edge_->Reply(reply);
  }
}

void Coordinator::PublishProgress(double now) {
  last_progress_ = now;
  bool published = false;
  std::optional<protocol::Progress> latest_ended;
  double latest_end = -1.0;
  for (const protocol::Progress& p : scheduler_->Progress()) {
    // Finished sweeps are announced for a few seconds, so late watchers still see the end.
    if (protocol::HasEnded(p.state)) {
      auto [it, inserted] = finished_published_.emplace(p.sweep_id, now);
      if (!inserted && now - it->second > 5.0) {
        if (it->second > latest_end) {
          latest_end = it->second;
          latest_ended = p;
        }
        continue;
      }
    }
    edge_->PublishProgress(p);
    published = true;
  }
  // Idle is not gone: a worker this coordinator bound accepts another participant's assignments
  // once it has heard nothing from it for kBoundSilentS (worker_core.h), so an idle coordinator
  // keeps saying it is alive with the sweep that ended last (workers and watchers ignore an end
  // they have heard).
  if (!published && latest_ended) edge_->PublishProgress(*latest_ended);
}

}  // namespace hopsweep::coordinator
