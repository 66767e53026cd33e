#pragma once

#include <atomic>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "coordinator/dds_edge.h"
#include "coordinator/events.h"
#include "coordinator/query_pool.h"
#include "coordinator/quotas.h"
#include "coordinator/scheduler.h"
#include "core/store/results_store.h"

// The coordinator process's core: one loop thread that owns the scheduler and the database,
// fed by the DDS edge. `hopsweep-coordinator` runs it until SIGTERM; `hopsweep run` embeds it.

namespace hopsweep::coordinator {

struct CoordinatorOptions {
  std::string db_path = "hopsweep.db";
  dds::DdsConfig dds;
  SchedulerOptions scheduler;
  double progress_period_s = 0.5;  // how often progress is published
  double tick_period_s = 0.1;      // lease and timeout checks
  double commit_interval_s = 0.25; // result writes grouped per transaction (ResultsStore)
  // The receiver's own check of each sender's role on a secured domain (dds_edge.h). Always on
  // in hopsweep-coordinator, which has no flag for it; off only in the test that shows what the
  // check stops (tests/integration/unchecked_coordinator.cc).
  bool check_sender_roles = true;
  // Replies cached and submits de-duplicated per (sender's certificate subject, client id,
  // request id) on a secured domain. false keys them by the ids alone: a test's counterpart only.
  bool replies_per_sender = true;
  Quotas quotas;  // per owner, checked at submit (quotas.h); none by default
};

struct CoordinatorStatus {
  std::vector<protocol::Progress> sweeps;
  std::vector<WorkerStatus> workers;
  std::uint32_t workers_alive = 0;
  SchedulerCounters counters;
  std::uint64_t wrong_version = 0;
  std::uint64_t malformed_messages = 0;
};

class Coordinator {
 public:
  explicit Coordinator(CoordinatorOptions options);
  ~Coordinator();
  Coordinator(const Coordinator&) = delete;
  Coordinator& operator=(const Coordinator&) = delete;

  void Start();
  void Stop();

  // Thread-safe: run on the loop thread and wait for the answer.
  SubmitResult Submit(const std::string& spec_text, const std::string& source);
  CoordinatorStatus Status();

 private:
  void Loop();
  void Handle(Event& event, double now);
  void ReloadAfterStoreFailure(const std::string& what, double now);
  std::uint32_t reloads_ = 0;
  void HandleControl(const ControlEvent& control, double now);
  // The key of a control request's reply in the cache and of a submit's stored request.
  std::string RequestKey(const ControlEvent& control) const;
  void AnswerSubmit(const protocol::ControlRequest& request, const Requester& owner, const std::string& request_key,
                    double now, protocol::ControlReply& reply);
  // Why a submit would exceed its owner's quotas; unset when it may go ahead (or is a resend).
  std::optional<std::string> SubmitQuotaRefusal(const protocol::ControlRequest& request, const Requester& owner,
                                                const std::string& request_key);
  void AnswerStatus(const protocol::ControlRequest& request, protocol::ControlReply& reply);
  // A design run against this coordinator (`hopsweep design SPEC --remote`), recorded so that
  // `design ID` and the dashboard know it; a spec that is not a valid design writes nothing.
  void AnswerRecordDesign(const protocol::ControlRequest& request, protocol::ControlReply& reply);
  void RunQuery(protocol::ControlRequest request);
  void PublishProgress(double now);
  CoordinatorStatus StatusOnLoop() const;

  CoordinatorOptions options_;
  EventQueue queue_;
  store::ResultsStore store_;
  std::unique_ptr<DdsEdge> edge_;
  std::unique_ptr<Scheduler> scheduler_;
  std::map<std::string, std::set<std::string>> workers_by_participant_;
  std::map<std::string, std::string> participant_of_worker_;
  std::map<std::string, double> finished_published_;
  std::map<std::string, protocol::ControlReply> reply_cache_;
  std::deque<std::string> reply_order_;
  std::thread loop_;
  std::unique_ptr<QueryPool> queries_;
  std::atomic<bool> stop_{false};
  double last_progress_ = 0;
};

double MonotonicSeconds();

}  // namespace hopsweep::coordinator
