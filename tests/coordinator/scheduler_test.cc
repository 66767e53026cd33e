#include "coordinator/scheduler.h"
#include "core/model/units.h"

#include <gtest/gtest.h>

#include "tests/scratch_dir.h"
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "coordinator/job_transport.h"
#include "core/spec/job_plan.h"
#include "core/spec/spec_error.h"
#include "core/spec/sweep_spec.h"
#include "core/spec/verify_pick.h"
#include "core/store/results_store.h"
#include "core/model/sample_fields.h"

// The scheduler driven without DDS: an in-process JobTransport records every Assignment, fake
// workers answer them with fabricated values (it is a scheduling test, not a physics one), and
// results go through the real SQLite store in a fresh directory per test. Time is explicit.

namespace hopsweep::coordinator {
namespace {

using protocol::Assignment;
using protocol::SampleRole;
using protocol::WorkerInfo;
using SweepProgress = protocol::Progress;

// A result as a test writes it, row by row; packed (as a worker packs it) when delivered.
struct ResultSample {
  std::uint32_t offset = 0;
  model::SampleStatus status = model::SampleStatus::kOk;
  std::string message;
  std::vector<double> values;
  double wall_time_us = 0;
  double theta0_rad = 0;  // 0 for a grid point: its grid angle is filled in
  SampleRole role = SampleRole::kGridPoint;
};

const spec::SweepSpec& ParsedSpec(const std::string& text) {
  static std::map<std::string, spec::SweepSpec> parsed;
  auto it = parsed.find(text);
  if (it == parsed.end()) it = parsed.emplace(text, spec::ParseSpec(text, "test", {})).first;
  return it->second;
}

struct ResultBatchIn {
  WorkerInfo worker;
  std::uint32_t model_version = HOPSWEEP_MODEL_VERSION;
  std::string sweep_id;
  std::uint64_t job = 0;
  std::uint32_t attempt = 0;
  std::uint64_t begin = 0;
  bool last = false;
  std::vector<ResultSample> samples;
  std::vector<protocol::SearchOutcome> optima;
  std::string spec_text;  // the assignment's: grid angles come from it

  operator protocol::ResultBatch() const {
    protocol::ResultBatch b{worker, model_version, sweep_id, job, attempt, begin, last, {}, optima};
    protocol::SampleColumns columns;
    columns.Clear(model::SampleFields().size());
    const spec::SweepSpec* spec = spec_text.empty() ? nullptr : &ParsedSpec(spec_text);
    for (const ResultSample& s : samples) {
      double theta0 = s.theta0_rad;
      if (theta0 == 0 && spec && s.role == SampleRole::kGridPoint && begin + s.offset < spec->total_points) {
        theta0 = spec::PointAt(*spec, begin + s.offset).gait.touchdown_angle_rad;
      }
      columns.Append(s.offset, theta0, s.status, s.role, static_cast<float>(s.wall_time_us), s.values, s.message);
      // A short or long value list is padded or cut by Append; the packed block then has the
      // right shape, so such rows are made malformed the way a scheduler sees them: NaN.
      if (s.values.size() != model::SampleFields().size()) {
        columns.values[(columns.size() - 1) * columns.field_count] = std::numeric_limits<double>::quiet_NaN();
      }
    }
    b.samples = protocol::Pack(columns);
    return b;
  }
};

// ---------------------------------------------------------------------------------------------
// Timing: every duration the tests use, in seconds unless named _ms.

// Lease of the default options: short, so lease tests need only small clock jumps.
constexpr std::uint32_t kLeaseMs = 1000;
constexpr double kLeaseS = kLeaseMs / 1000.0;
// Worker timeout of the default options: five leases, so a worker that asks regularly while
// its jobs are leased is never dropped by accident.
constexpr double kWorkerTimeoutS = 5.0;
// Quarantine threshold of the default options (the scheduler's own default).
constexpr std::uint32_t kMaxFailures = 3;
// How far past (or before) a deadline the clock is put to test it: far above double round-off
// of times ~10 s (~1e-15 s) and far below every duration above.
constexpr double kMargin = 0.01;
// Clock advance per fake-worker round: a worker that answers every job immediately finishes the
// small sweeps below in a handful of rounds, well inside one lease.
constexpr double kRoundS = 0.001;
// A fake worker gives up after this many rounds: the sweeps below need at most ~10.
constexpr int kMaxRounds = 1000;
// Credits a fake worker reports (one job per thread plus one queued, like a 1-thread worker).
constexpr std::uint32_t kWorkerCredits = 2;
// Threads a fake worker announces: enough that the credits each test asks with are never capped
// (a worker gets at most threads + 1 jobs; CreditsAreCappedByTheThreadsAWorkerFirstAnnounced
// tests the cap itself).
constexpr std::uint32_t kFakeThreads = 16;

// ---------------------------------------------------------------------------------------------
// Specs: 8 apex heights x 4 touchdown angles = 32 points. Theta0 is the innermost axis, the
// sweep has 8 theta0 lines, fewer than kMinJobs, so each job is one line: 8 jobs of 4 points.

constexpr std::uint64_t kTotal = 32;
constexpr std::uint64_t kJobSize = 4;
constexpr std::uint64_t kJobs = 8;

std::string SpecText(const std::string& name, double mass_kg = 10.0,
                     const std::string& theta0 = "[5.0, 10.0, 15.0, 20.0]") {
  return "name = \"" + name + "\"\n"
         "model = \"slip\"\n"
         "[robot]\n"
         "m = " + std::to_string(mass_kg) + "\n"
         "k = 10000.0\n"
         "L = 0.5\n"
         "b = 5.0\n"
         "h = [0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90]\n"
         "theta0 = " + theta0 + "\n";
}

// A spec the parser rejects: a negative mass.
const std::string kBadSpec = R"(name = "bad"
[robot]
m = -1.0
k = 10000.0
h = 0.57
theta0 = 10.0
)";

// ---------------------------------------------------------------------------------------------
// Scaffolding.

using ScratchDir = hopsweep::testing::ScratchDir;  // tests/scratch_dir.h

// The test seam: every assignment the scheduler sends, in order.
class RecordingTransport : public JobTransport {
 public:
  void Assign(const Assignment& assignment) override { log.push_back(assignment); }
  std::vector<Assignment> log;
};

// The output that tags a stored row with the point it answers: one the store keeps for every
// status (not gait-only), so it is there for failed points too.
constexpr const char* kTagField = "iterations";

// Fabricated outputs of point `idx`: every field is idx + field / 1000, and the tag field and
// ehat are exactly idx, so a stored row shows which point it answers.
std::vector<double> ValuesFor(std::uint64_t idx) {
  std::vector<double> values(model::SampleFields().size());
  for (std::size_t f = 0; f < values.size(); ++f) {
    values[f] = static_cast<double>(idx) + static_cast<double>(f) / 1000.0;
  }
  values[model::SampleFieldIndex("ehat")] = static_cast<double>(idx);
  values[model::SampleFieldIndex(kTagField)] = static_cast<double>(idx);
  return values;
}

// The offsets an assignment asks for (empty means all of [begin, end)).
std::vector<std::uint32_t> OffsetsOf(const Assignment& a) {
  if (!a.offsets.empty()) return a.offsets;
  std::vector<std::uint32_t> all;
  for (std::uint64_t i = 0; i < a.end - a.begin; ++i) all.push_back(static_cast<std::uint32_t>(i));
  return all;
}

// A sample with the given status name; "exploded" (no status: the wire refuses unknown ones)
// makes it malformed as the scheduler sees it instead, a search's sample in a grid sweep.
ResultSample SampleFor(std::uint64_t begin, std::uint32_t offset,
                       const std::string& status = "ok") {
  ResultSample s;
  s.offset = offset;
  if (status == "exploded") s.role = SampleRole::kEvaluation;
  else s.status = *model::ParseSampleStatus(status);
  s.values = ValuesFor(begin + offset);
  s.wall_time_us = 100.0;
  return s;
}

ResultBatchIn BatchHeader(const Assignment& a) {
  ResultBatchIn b;
  b.spec_text = a.spec_text;
  b.worker = {a.worker_id, "testhost", "test", 0};
  b.sweep_id = a.sweep_id;
  b.job = a.job;
  b.attempt = a.attempt;
  b.begin = a.begin;
  return b;
}

// The answer to `a` for the given offsets (default: all it asks for), in one batch.
ResultBatchIn Answer(const Assignment& a, std::optional<std::vector<std::uint32_t>> offsets = {},
                     bool last = true) {
  ResultBatchIn b = BatchHeader(a);
  b.last = last;
  for (std::uint32_t off : offsets ? *offsets : OffsetsOf(a)) {
    b.samples.push_back(SampleFor(a.begin, off));
  }
  return b;
}

// A worker as the scheduler sees it: asks with credits and the count of jobs it has received,
// and receives what the transport addressed to it.
class FakeWorker {
 public:
  FakeWorker(std::string id, RecordingTransport& transport) : transport_(transport) {
    info_.id = std::move(id);
    info_.host = "testhost";
    info_.build_version = "test";
    info_.threads = kFakeThreads;
  }
  const WorkerInfo& info() const { return info_; }
  const std::string& id() const { return info_.id; }
  std::uint64_t received() const { return received_; }
  void set_received(std::uint64_t n) { received_ = n; }

  // Sends a work request (reporting what it has received so far) and returns the assignments
  // that reached it since it last looked, including those sent before this request.
  std::vector<Assignment> Ask(Scheduler& scheduler, std::uint32_t credits, double now) {
    scheduler.OnWorkRequest({info_, credits, received_, {}, {}, {}}, now);
    return Inbox();
  }
  // Assignments addressed to this worker since the last look; they count as received.
  // Drops (stop computing a job) are kept apart, in drops(): they are not jobs received.
  std::vector<Assignment> Inbox() {
    std::vector<Assignment> out;
    for (; cursor_ < transport_.log.size(); ++cursor_) {
      const Assignment& a = transport_.log[cursor_];
      if (a.worker_id != info_.id) continue;
      (a.drop ? drops_ : out).push_back(a);
    }
    received_ += out.size();
    return out;
  }
  const std::vector<Assignment>& drops() {
    Inbox();
    return drops_;
  }
  // A request naming the jobs it holds and, after a restart of its own, the one it crashed on.
  void Tell(Scheduler& scheduler, std::vector<protocol::JobRef> held, std::vector<protocol::JobRef> crashed,
            double now) {
    scheduler.OnWorkRequest({info_, 0, received_, std::move(held), {}, std::move(crashed)}, now);
  }

 private:
  RecordingTransport& transport_;
  WorkerInfo info_;
  std::vector<Assignment> drops_;
  std::uint64_t received_ = 0;
  std::size_t cursor_ = 0;
};

SchedulerOptions DefaultOptions() {
  SchedulerOptions o;
  o.lease_ms = kLeaseMs;
  o.max_failures = kMaxFailures;
  o.worker_timeout_s = kWorkerTimeoutS;
  // Tests of a restart drive adoption themselves (AJobAWorkerHeldAcrossARestartIsAdopted...).
  o.adopt_window_s = 0;
  // Orphaned jobs go first at once, as failed ones do; AnOrphanWaitsBehindFreshJobs... tests the
  // grace itself.
  o.orphan_grace_s = 0;
  // Credits are the threads' (tests of the cap on unproven workers set it themselves).
  o.unproven_jobs = 1000;
  return o;
}

class SchedulerTest : public ::testing::Test {
 protected:
  SchedulerTest() {
    OpenStore();
    NewScheduler();
  }

  void OpenStore() {
    store_ = std::make_unique<store::ResultsStore>(dir_.path() + "/results.db",
                                                   store::ResultsStore::Access::kWrite);
  }
  void NewScheduler(SchedulerOptions options = DefaultOptions()) {
    scheduler_.reset();
    scheduler_ = std::make_unique<Scheduler>(*store_, transport_, options);
  }
  // A coordinator restart: scheduler and database connection gone, the file stays.
  void Restart(SchedulerOptions options = DefaultOptions()) {
    scheduler_.reset();
    store_.reset();
    OpenStore();
    NewScheduler(options);
  }

  std::string SubmitOk(const std::string& text, double now) {
    const SubmitResult r = scheduler_->Submit(text, "test.toml", now);
    EXPECT_TRUE(r.ok) << r.error;
    return r.sweep_id;
  }

  // Asks with kWorkerCredits and answers everything at once until no more work comes.
  // Returns every assignment the worker got.
  std::vector<Assignment> RunWorker(FakeWorker& worker, double& now) {
    std::vector<Assignment> all;
    for (int round = 0; round < kMaxRounds; ++round) {
      const std::vector<Assignment> got = worker.Ask(*scheduler_, kWorkerCredits, now);
      if (got.empty()) break;
      for (const Assignment& a : got) scheduler_->OnResults(Answer(a), now);
      all.insert(all.end(), got.begin(), got.end());
      now += kRoundS;
    }
    return all;
  }

  std::optional<SweepProgress> ProgressOf(const std::string& id) const {
    for (const SweepProgress& p : scheduler_->Progress()) {
      if (p.sweep_id == id) return p;
    }
    return std::nullopt;
  }

  // idx -> stored tag field, for every stored point of the sweep (NaN if the tag is NULL);
  // the number of rows the query returned in `rows`.
  std::map<std::uint64_t, double> Stored(const std::string& id, std::size_t* rows = nullptr) {
    std::map<std::uint64_t, double> out;
    std::size_t n = 0;
    const std::size_t idx_col = store::ResultsStore::ColumnIndex("idx"), tag_col = store::ResultsStore::ColumnIndex(kTagField);
    store_->Query(id, {}, [&](const std::vector<store::ResultsStore::Cell>& cells) {
      ++n;
      if (!cells[idx_col]) return;
      const auto idx = static_cast<std::uint64_t>(std::get<double>(*cells[idx_col]));
      out[idx] = cells[tag_col] ? std::get<double>(*cells[tag_col])
                                : std::numeric_limits<double>::quiet_NaN();
    });
    if (rows) *rows = n;
    return out;
  }

  // The stored points of the sweep in [begin, end), ascending.
  std::vector<std::uint64_t> DoneIn(const std::string& id, std::uint64_t begin, std::uint64_t end) {
    std::vector<std::uint64_t> done;
    for (const auto& [idx, tag] : Stored(id)) {
      if (idx >= begin && idx < end) done.push_back(idx);
    }
    return done;
  }

  std::string StoredState(const std::string& id) {
    const auto row = store_->Sweep(id);
    return row ? std::string(protocol::Name(row->state)) : "(no row)";
  }

  ScratchDir dir_;
  std::unique_ptr<store::ResultsStore> store_;
  RecordingTransport transport_;
  std::unique_ptr<Scheduler> scheduler_;
};

std::set<std::uint64_t> JobsOf(const std::vector<Assignment>& assignments) {
  std::set<std::uint64_t> jobs;
  for (const Assignment& a : assignments) jobs.insert(a.job);
  return jobs;
}

// ---------------------------------------------------------------------------------------------
// The test specs are cut as the comments above say (a guard for every count below).

TEST(SchedulerSpecs, TestSpecIsEightJobsOfFourPoints) {
  const spec::SweepSpec s = spec::ParseSpec(SpecText("plan"), "test.toml", {});
  EXPECT_EQ(s.total_points, kTotal);
  EXPECT_EQ(spec::JobSize(s), kJobSize);
  EXPECT_EQ(spec::JobCount(s), kJobs);
}

// 1. ------------------------------------------------------------------------------------------

TEST_F(SchedulerTest, InvalidSpecIsRejectedWithTheSpecErrorAndWritesNothing) {
  std::string expected;
  try {
    spec::ParseSpec(kBadSpec, "bad.toml", DefaultOptions().limits);
    FAIL() << "the test's bad spec parsed";
  } catch (const spec::SpecError& e) {
    expected = e.what();
  }
  FakeWorker w("w1", transport_);
  w.Ask(*scheduler_, kWorkerCredits, 0.0);  // a worker is waiting: still nothing may be sent

  const SubmitResult r = scheduler_->Submit(kBadSpec, "bad.toml", 0.0);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, expected);
  EXPECT_NE(r.error.find("robot.m"), std::string::npos) << r.error;
  EXPECT_TRUE(r.sweep_id.empty());
  EXPECT_TRUE(store_->Sweeps().empty());
  EXPECT_TRUE(scheduler_->Progress().empty());
  EXPECT_FALSE(scheduler_->HasActiveSweeps());
  EXPECT_TRUE(transport_.log.empty());
}

// 2. ------------------------------------------------------------------------------------------

TEST_F(SchedulerTest, SubmitCreatesARunningSweepAndWaitsForAWorkerToAsk) {
  const std::string text = SpecText("valid");
  const SubmitResult r = scheduler_->Submit(text, "valid.toml", 0.0);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.total, kTotal);
  EXPECT_EQ(r.jobs, kJobs);
  EXPECT_TRUE(r.error.empty());

  const std::vector<store::SweepRow> rows = store_->Sweeps();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].id, r.sweep_id);
  EXPECT_EQ(rows[0].name, "valid");
  EXPECT_EQ(rows[0].state, protocol::SweepState::kRunning);
  EXPECT_EQ(rows[0].total, kTotal);
  EXPECT_EQ(rows[0].job_size, kJobSize);
  EXPECT_EQ(rows[0].spec_text, text);

  const auto p = ProgressOf(r.sweep_id);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->state, protocol::SweepState::kRunning);
  EXPECT_EQ(p->total, kTotal);
  EXPECT_EQ(p->done, 0u);
  EXPECT_TRUE(scheduler_->HasActiveSweeps());
  EXPECT_FALSE(scheduler_->IsFinished(r.sweep_id));

  EXPECT_TRUE(transport_.log.empty()) << "nothing is sent before a worker asks";
  scheduler_->Tick(kMargin);
  EXPECT_TRUE(transport_.log.empty()) << "a tick with no worker sends nothing";

  FakeWorker w("w1", transport_);
  const std::vector<Assignment> got = w.Ask(*scheduler_, 1, kMargin);
  ASSERT_EQ(got.size(), 1u);
  const Assignment& a = got[0];
  EXPECT_EQ(a.worker_id, "w1");
  EXPECT_EQ(a.sweep_id, r.sweep_id);
  EXPECT_LT(a.job, kJobs);
  EXPECT_EQ(a.attempt, 0u);
  EXPECT_EQ(a.begin, a.job * kJobSize);
  EXPECT_EQ(a.end, a.begin + kJobSize);
  EXPECT_TRUE(a.offsets.empty());
  EXPECT_EQ(a.spec_text, text);
  EXPECT_EQ(a.lease_ms, kLeaseMs);
  EXPECT_EQ(scheduler_->WorkersAlive(), 1u);
}

// 3. ------------------------------------------------------------------------------------------

TEST_F(SchedulerTest, CreditsLimitAssignmentsAndInFlightJobsCountAgainstThem) {
  SubmitOk(SpecText("credits"), 0.0);
  FakeWorker w("w1", transport_);

  scheduler_->OnWorkRequest({w.info(), 2, 0, {}, {}, {}}, 0.0);
  ASSERT_EQ(transport_.log.size(), 2u);
  EXPECT_NE(transport_.log[0].job, transport_.log[1].job);

  // Same report again: both assignments are still in flight, so the 2 credits are used up.
  scheduler_->OnWorkRequest({w.info(), 2, 0, {}, {}, {}}, 0.01);
  EXPECT_EQ(transport_.log.size(), 2u);

  // Both arrived; one slot free.
  scheduler_->OnWorkRequest({w.info(), 1, 2, {}, {}, {}}, 0.02);
  ASSERT_EQ(transport_.log.size(), 3u);
  EXPECT_EQ(JobsOf(transport_.log).size(), 3u) << "three distinct jobs";

  // Zero credits: nothing, however many it has received.
  scheduler_->OnWorkRequest({w.info(), 0, 3, {}, {}, {}}, 0.03);
  EXPECT_EQ(transport_.log.size(), 3u);
}

// 4. ------------------------------------------------------------------------------------------

// An adaptive sweep (theta0 = "optimize"): each job is one cell; its search's samples come at
// angles the worker chose. The optimum sample is the cell's point, the others are stored as its
// evaluations and do not count as points; a grid-point sample on an adaptive sweep, or an angle
// outside the search range, is malformed and ignored.
TEST_F(SchedulerTest, AdaptiveCellsRecordTheOptimumAsThePointAndEveryEvaluation) {
  const std::string id = SubmitOk(
      "name = \"adaptive\"\nmodel = \"slip\"\n[robot]\nh = [0.6, 0.7]\ntheta0 = \"optimize\"\n", 0.0);
  FakeWorker w("w1", transport_);
  using model::kDegToRad;
  double now = 0.0;
  int jobs = 0;
  for (int round = 0; round < kMaxRounds; ++round) {
    const std::vector<Assignment> got = w.Ask(*scheduler_, kWorkerCredits, now);
    if (got.empty()) break;
    for (const Assignment& a : got) {
      ++jobs;
      ASSERT_EQ(a.end - a.begin, 1u) << "one cell per job";
      ResultBatchIn b = BatchHeader(a);
      b.last = true;
      for (double deg : {10.0, 20.0, 15.0, 16.0}) {
        ResultSample s = SampleFor(a.begin, 0);
        s.theta0_rad = deg * kDegToRad;
        s.role = deg == 16.0 ? SampleRole::kOptimum : SampleRole::kEvaluation;
        b.samples.push_back(s);
      }
      ResultSample grid = SampleFor(a.begin, 0);  // wrong role for this sweep
      b.samples.push_back(grid);
      ResultSample outside = SampleFor(a.begin, 0);
      outside.role = SampleRole::kEvaluation;
      outside.theta0_rad = 50.0 * kDegToRad;  // beyond the default 35 deg range
      b.samples.push_back(outside);
      b.optima.push_back({0, model::OptimumStatus::kOk, 16.0 * kDegToRad, 16.0 * kDegToRad, std::nullopt, false,
                          false, 4});
      scheduler_->OnResults(b, now);
    }
    now += kRoundS;
  }
  EXPECT_EQ(jobs, 2);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Counts(id).done, 2u);
  EXPECT_EQ(scheduler_->counters().malformed, 4u);  // two per cell
  // The point of each cell is its optimum, at 16 deg.
  store_->Query(id, {}, [&](const std::vector<store::ResultsStore::Cell>& row) {
    EXPECT_NEAR(std::get<double>(*row[store::ResultsStore::ColumnIndex("theta0_deg")]), 16.0, 1e-12);
  });
  const auto searches = store_->Searches(id);
  ASSERT_EQ(searches.size(), 2u);
  for (const auto& [idx, row] : searches) {
    EXPECT_EQ(row.outcome.status, model::OptimumStatus::kOk);
    EXPECT_NEAR(row.outcome.theta0_opt_rad / kDegToRad, 16.0, 1e-12);
    EXPECT_FALSE(row.outcome.theta0_crit_rad.has_value());
    EXPECT_EQ(row.stored_evaluations, 3u);  // 10, 20 and 15 deg; the optimum is the point
  }
}

// An assignment the worker never received (written before the coordinator's writer had matched
// the new worker's reader) is sent again, unchanged, once it is overdue; not before, and not
// when the worker reports having it.
TEST_F(SchedulerTest, AnAssignmentTheWorkerNeverReceivedIsSentAgainUnchanged) {
  SubmitOk(SpecText("lost"), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> first = w.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(first.size(), 1u);
  w.set_received(0);  // ...but it never arrived
  EXPECT_TRUE(w.Ask(*scheduler_, 1, 0.5).empty()) << "not overdue yet: no copy, no new job";
  const std::vector<Assignment> again = w.Ask(*scheduler_, 1, 0.5 + Scheduler::kResendAfterS);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].job, first[0].job);
  EXPECT_EQ(again[0].attempt, first[0].attempt) << "a copy, not a re-issue";
  EXPECT_EQ(scheduler_->counters().resent, 1u);
  EXPECT_EQ(scheduler_->counters().reissued, 0u);
  // Once it reports the job received, nothing more is re-sent.
  w.set_received(1);
  const std::vector<Assignment> later = w.Ask(*scheduler_, 1, 5.0);
  for (const Assignment& a : later) EXPECT_NE(a.job, first[0].job);
  EXPECT_EQ(scheduler_->counters().resent, 1u);
}

TEST_F(SchedulerTest, FullRunRecordsEveryPointOnceAndFinishesDone) {
  const std::string id = SubmitOk(SpecText("full"), 0.0);
  FakeWorker w("w1", transport_);
  double now = 0.0;
  // Answer like RunWorker, but make the last point of every job fall over, to check `failed`.
  std::vector<Assignment> all;
  for (int round = 0; round < kMaxRounds; ++round) {
    const std::vector<Assignment> got = w.Ask(*scheduler_, kWorkerCredits, now);
    if (got.empty()) break;
    for (const Assignment& a : got) {
      ResultBatchIn b = Answer(a);
      b.samples.back().status = model::SampleStatus::kFalls;
      scheduler_->OnResults(b, now);
    }
    all.insert(all.end(), got.begin(), got.end());
    now += kRoundS;
  }
  EXPECT_EQ(all.size(), kJobs) << "each job assigned exactly once";
  EXPECT_EQ(JobsOf(all).size(), kJobs);

  EXPECT_EQ(StoredState(id), "done");
  EXPECT_TRUE(scheduler_->IsFinished(id));
  EXPECT_FALSE(scheduler_->HasActiveSweeps());
  const store::SweepCounts counts = store_->Counts(id);
  EXPECT_EQ(counts.done, kTotal);
  EXPECT_EQ(counts.failed, kJobs);

  std::size_t rows = 0;
  const std::map<std::uint64_t, double> stored = Stored(id, &rows);
  EXPECT_EQ(rows, kTotal) << "one row per point";
  ASSERT_EQ(stored.size(), kTotal);
  for (std::uint64_t idx = 0; idx < kTotal; ++idx) {
    ASSERT_TRUE(stored.count(idx)) << idx;
    EXPECT_EQ(stored.at(idx), static_cast<double>(idx)) << "the answer recorded for point " << idx;
  }

  const auto p = ProgressOf(id);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->state, protocol::SweepState::kDone);
  EXPECT_EQ(p->done, kTotal);
  EXPECT_EQ(p->failed, kJobs);
  EXPECT_EQ(p->duplicates, 0u);
  EXPECT_EQ(p->quarantined_jobs, 0u);
  EXPECT_TRUE(p->message.empty()) << p->message;
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);
  EXPECT_EQ(scheduler_->counters().reissued, 0u);
  EXPECT_EQ(scheduler_->counters().malformed, 0u);
}

// 5. ------------------------------------------------------------------------------------------

TEST_F(SchedulerTest, TheSameBatchTwiceIsRecordedOnceAndCountedAsDuplicates) {
  const std::string id = SubmitOk(SpecText("dup"), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> got = w.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(got.size(), 1u);
  const ResultBatchIn batch = Answer(got[0]);

  scheduler_->OnResults(batch, 0.1);
  EXPECT_EQ(store_->Counts(id).done, kJobSize);
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);

  scheduler_->OnResults(batch, 0.2);
  EXPECT_EQ(store_->Counts(id).done, kJobSize);
  std::size_t rows = 0;
  EXPECT_EQ(Stored(id, &rows).size(), kJobSize);
  EXPECT_EQ(rows, kJobSize);
  EXPECT_EQ(scheduler_->counters().duplicates, kJobSize);
  const auto p = ProgressOf(id);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->done, kJobSize);
  EXPECT_EQ(p->duplicates, kJobSize);
  EXPECT_EQ(store_->Sweep(id)->duplicates, kJobSize);
  EXPECT_EQ(scheduler_->counters().malformed, 0u);
}

// A worker writes a batch again when it is not acknowledged in time or a coordinator matches it
// anew: found stored as it is, from that worker, the copy was computed once and is counted apart
// from duplicates. The same points from another worker (a re-issued job) were computed twice.
TEST_F(SchedulerTest, ABatchWrittenAgainIsCountedAsRewrittenAndAnotherWorkersCopyAsDuplicates) {
  const std::string id = SubmitOk(SpecText("rewrite"), 0.0);
  FakeWorker w("w1", transport_), other("w2", transport_);
  const std::vector<Assignment> got = w.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(got.size(), 1u);
  protocol::ResultBatch batch = Answer(got[0]);
  scheduler_->OnResults(batch, 0.1);
  ASSERT_EQ(store_->Counts(id).done, kJobSize);

  batch.rewritten = true;
  scheduler_->OnResults(batch, 0.2);
  EXPECT_EQ(scheduler_->counters().rewritten, kJobSize);
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);
  EXPECT_EQ(ProgressOf(id)->duplicates, 0u);

  // The same job's points computed by another worker (it held an earlier attempt elsewhere:
  // here, simply the same values under its name), written again: not this worker's stored block.
  protocol::ResultBatch copy = batch;
  copy.worker.id = other.id();
  scheduler_->OnResults(copy, 0.3);
  EXPECT_EQ(scheduler_->counters().rewritten, kJobSize);
  EXPECT_EQ(scheduler_->counters().duplicates, kJobSize);
  EXPECT_EQ(ProgressOf(id)->duplicates, kJobSize);
  EXPECT_EQ(store_->Counts(id).done, kJobSize);
}

// 6. ------------------------------------------------------------------------------------------

TEST_F(SchedulerTest, JobsOfALostWorkerAreReissuedAndItsLateResultsAreDuplicates) {
  const std::string id = SubmitOk(SpecText("lost"), 0.0);
  FakeWorker a("worker-a", transport_), b("worker-b", transport_);
  const std::vector<Assignment> held = a.Ask(*scheduler_, 2, 0.0);
  ASSERT_EQ(held.size(), 2u);

  scheduler_->OnWorkerLost("worker-a", 0.1);
  EXPECT_EQ(scheduler_->counters().reissued, 2u);
  EXPECT_EQ(scheduler_->WorkersAlive(), 0u);

  double now = 0.2;
  const std::vector<Assignment> by_b = RunWorker(b, now);
  const std::set<std::uint64_t> b_jobs = JobsOf(by_b);
  EXPECT_EQ(b_jobs.size(), kJobs) << "B ran every job, A's included";
  for (const Assignment& h : held) {
    EXPECT_TRUE(b_jobs.count(h.job)) << "job " << h.job << " of the lost worker";
    for (const Assignment& x : by_b) {
      if (x.job == h.job) {
        EXPECT_EQ(x.attempt, h.attempt + 1) << "a re-issue is a new attempt";
      }
    }
  }
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Counts(id).done, kTotal);
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);

  // A was only partitioned away: its results arrive late.
  for (const Assignment& h : held) scheduler_->OnResults(Answer(h), now);
  EXPECT_EQ(scheduler_->counters().duplicates, 2 * kJobSize);
  EXPECT_EQ(store_->Counts(id).done, kTotal);
  std::size_t rows = 0;
  Stored(id, &rows);
  EXPECT_EQ(rows, kTotal);
  const auto p = ProgressOf(id);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->done, kTotal);
  EXPECT_EQ(p->duplicates, 2 * kJobSize);
  EXPECT_EQ(p->state, protocol::SweepState::kDone);
}

// 7. ------------------------------------------------------------------------------------------

TEST_F(SchedulerTest, AJobNotAnsweredWithinItsLeaseIsReissuedAfterTheDeadline) {
  SubmitOk(SpecText("lease"), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> first = w.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(first.size(), 1u);

  scheduler_->Tick(kLeaseS - kMargin);
  EXPECT_EQ(scheduler_->counters().reissued, 0u) << "not before the deadline";

  scheduler_->Tick(kLeaseS + kMargin);
  EXPECT_EQ(scheduler_->counters().reissued, 1u);
  EXPECT_EQ(scheduler_->WorkersAlive(), 1u) << "the lease, not the worker, expired";

  // The next free slot gets the expired job again, before any untouched one.
  const std::vector<Assignment> again = w.Ask(*scheduler_, 1, kLeaseS + 2 * kMargin);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].job, first[0].job);
  EXPECT_EQ(again[0].attempt, first[0].attempt + 1);
  EXPECT_TRUE(again[0].offsets.empty()) << "nothing of it was done";
}

// A worker that keeps saying it holds a job, and stores points meanwhile (of other jobs here),
// is computing it: the lease is renewed by every request, so a job longer than the lease is
// never re-issued while its worker is alive and working.
TEST_F(SchedulerTest, AHeldJobsLeaseIsRenewedByEveryRequestThatNamesItWhileItsWorkerStoresPoints) {
  SubmitOk(SpecText("renew"), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> first = w.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(first.size(), 1u);
  const protocol::JobRef held{first[0].sweep_id, first[0].job, first[0].attempt};
  double now = 0.0;
  for (int i = 0; i < 5; ++i) {  // five leases long, asking every half lease
    now += kLeaseS / 2;
    scheduler_->OnWorkRequest({w.info(), 1, w.received(), {held}, {}, {}}, now);
    for (const Assignment& other : w.Inbox()) scheduler_->OnResults(Answer(other), now);
    scheduler_->Tick(now + kMargin);
  }
  EXPECT_EQ(scheduler_->counters().reissued, 0u) << "renewed, never expired";
  // A request that no longer names it (the worker lost it) lets the lease run out.
  scheduler_->OnWorkRequest({w.info(), 0, w.received(), {}, {}, {}}, now);
  scheduler_->Tick(now + kLeaseS + kMargin);
  EXPECT_EQ(scheduler_->counters().reissued, 1u);
  // A stale attempt renews nothing.
  const std::vector<Assignment> again = w.Ask(*scheduler_, 1, now + kLeaseS + 2 * kMargin);
  ASSERT_EQ(again.size(), 1u);
  const double later = now + kLeaseS + 2 * kMargin;
  scheduler_->OnWorkRequest({w.info(), 0, w.received(), {held}, {}, {}}, later + kLeaseS / 2);
  scheduler_->Tick(later + kLeaseS + kMargin);
  EXPECT_EQ(scheduler_->counters().reissued, 2u) << "the old attempt's name does not renew the new one";
}

// Naming jobs is not computing them: a worker that holds jobs and stores nothing loses them at
// their lease's end, with no failure counted against them (no quarantine however often).
TEST_F(SchedulerTest, AWorkerThatNamesItsJobsButStoresNothingLosesThemAtTheLeasesEndWithoutAFailure) {
  const std::string id = SubmitOk(SpecText("idler"), 0.0);
  FakeWorker idler("idler", transport_);
  double now = 0.0;
  for (std::uint32_t round = 0; round < 2 * kMaxFailures; ++round) {
    const std::vector<Assignment> got = idler.Ask(*scheduler_, 2, now);
    ASSERT_EQ(got.size(), 2u) << "round " << round;
    std::vector<protocol::JobRef> held;
    for (const Assignment& a : got) held.push_back({a.sweep_id, a.job, a.attempt});
    for (double t = now + kLeaseS / 4; t < now + kLeaseS + kMargin; t += kLeaseS / 4) {
      idler.Tell(*scheduler_, held, {}, t);
      scheduler_->Tick(t);
    }
    now += kLeaseS + 2 * kMargin;
    scheduler_->Tick(now);
  }
  EXPECT_EQ(scheduler_->counters().reissued, 4 * kMaxFailures);
  EXPECT_TRUE(store_->Quarantined(id).empty());
  FakeWorker good("good", transport_);
  RunWorker(good, now);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Counts(id).done, kTotal);
}

// A worker announcing 100,000 threads is taken at max_threads, and holds no more than
// unproven_jobs until it stores points: the honest worker beside it gets the rest at once.
TEST_F(SchedulerTest, AHoarderAnnouncingHugeThreadCountsHoldsOnlyWhatItHasShownItComputes) {
  SchedulerOptions options = DefaultOptions();
  options.unproven_jobs = 2;
  options.max_threads = 64;
  NewScheduler(options);
  SubmitOk(SpecText("hoard"), 0.0);
  WorkerInfo hoarder{"hoarder", "host", "test", 100000};
  scheduler_->OnWorkRequest({hoarder, 100001, 0, {}, {}, {}}, 0.0);
  EXPECT_EQ(transport_.log.size(), 2u) << "two jobs before it has stored anything";
  scheduler_->OnWorkRequest({hoarder, 100001, 2, {}, {}, {}}, 0.1);
  EXPECT_EQ(transport_.log.size(), 2u);
  const std::vector<WorkerStatus> workers = scheduler_->Workers(0.1);
  ASSERT_EQ(workers.size(), 1u);
  EXPECT_EQ(workers[0].info.threads, 64u) << "capped at max_threads";
  FakeWorker honest("honest", transport_);
  EXPECT_EQ(honest.Ask(*scheduler_, 2, 0.2).size(), 2u);
  // Each batch it stores lets it hold two more.
  scheduler_->OnResults(Answer(transport_.log[0]), 0.3);
  scheduler_->OnWorkRequest({hoarder, 100001, 2, {}, {}, {}}, 0.4);
  EXPECT_EQ(transport_.log.size(), 4u + 3u) << "one stored batch: 2 + 2 jobs, one of them done";
}

// A stopping worker hands back its queued jobs: they go to the next worker at once, with a new
// attempt, and are not counted as failures (no quarantine however often it happens).
TEST_F(SchedulerTest, JobsAStoppingWorkerReleasesGoToTheNextWorkerAtOnceWithoutAFailure) {
  SubmitOk(SpecText("release"), 0.0);
  FakeWorker leaving("w1", transport_), staying("w2", transport_);
  const std::vector<Assignment> held = leaving.Ask(*scheduler_, 2, 0.0);
  ASSERT_EQ(held.size(), 2u);
  std::vector<protocol::JobRef> released;
  for (const Assignment& a : held) released.push_back({a.sweep_id, a.job, a.attempt});
  // Released by another worker, or for another attempt: ignored.
  scheduler_->OnWorkRequest({staying.info(), 0, 0, {}, released, {}}, 0.01);
  scheduler_->OnWorkRequest({leaving.info(), 0, leaving.received(), {}, {{released[0].sweep_id, released[0].job, 7}}, {}}, 0.02);
  EXPECT_EQ(scheduler_->counters().released, 0u);
  for (int i = 0; i < static_cast<int>(kMaxFailures) + 1; ++i) {
    scheduler_->OnWorkRequest({leaving.info(), 0, leaving.received(), {}, released, {}}, 0.03 + i * 0.01);
    const std::vector<Assignment> again = leaving.Ask(*scheduler_, 2, 0.035 + i * 0.01);
    ASSERT_EQ(again.size(), 2u) << "round " << i;
    EXPECT_EQ(again[0].job, held[0].job) << "first in line";
    released.clear();
    for (const Assignment& a : again) released.push_back({a.sweep_id, a.job, a.attempt});
  }
  scheduler_->OnWorkRequest({leaving.info(), 0, leaving.received(), {}, released, {}}, 0.2);
  const std::vector<Assignment> taken = staying.Ask(*scheduler_, 2, 0.21);
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[0].job, held[0].job);
  EXPECT_EQ(taken[1].job, held[1].job);
  EXPECT_EQ(scheduler_->counters().reissued, 0u);
  EXPECT_EQ(scheduler_->counters().released, 2u * (kMaxFailures + 2));
  for (const Assignment& a : taken) scheduler_->OnResults(Answer(a), 0.3);
  EXPECT_TRUE(store_->Quarantined(taken[0].sweep_id).empty());
}

// 8. ------------------------------------------------------------------------------------------

// Infrastructure faults are never evidence against a job: however often the workers holding it
// are lost, its lease runs out or the coordinator restarts, it is handed out again, never
// quarantined.
TEST_F(SchedulerTest, AJobWhoseWorkersAreLostAnyNumberOfTimesIsNeverQuarantined) {
  const std::string id = SubmitOk(SpecText("unlucky"), 0.0);
  double now = 0.0;
  std::optional<std::uint64_t> unlucky;
  for (std::uint32_t round = 0; round < 3 * kMaxFailures; ++round) {
    FakeWorker victim("victim-" + std::to_string(round), transport_);
    const std::vector<Assignment> got = victim.Ask(*scheduler_, 1, now);
    ASSERT_EQ(got.size(), 1u);
    if (!unlucky) unlucky = got[0].job;
    EXPECT_EQ(got[0].job, *unlucky) << "the orphaned job goes first (no grace in these options)";
    if (round % 3 == 2) {
      scheduler_->Tick(now + kLeaseS + kMargin);  // its lease expires (a paused worker)
      now += kLeaseS + 2 * kMargin;
    } else {
      scheduler_->OnWorkerLost(victim.id(), now);
    }
    now += kRoundS;
  }
  EXPECT_EQ(scheduler_->counters().reissued, 3 * kMaxFailures);
  FakeWorker good("good", transport_);
  RunWorker(good, now);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Counts(id).done, kTotal);
  EXPECT_TRUE(store_->Quarantined(id).empty());
  EXPECT_EQ(ProgressOf(id)->quarantined_jobs, 0u);
}

// Evidence against the job: each restarted worker that crashed computing it says so. At
// max_failures reports (each counted once, however often a worker repeats it) it is quarantined.
TEST_F(SchedulerTest, AJobReportedCrashedByMaxFailuresWorkersIsQuarantinedAndTheSweepStillFinishes) {
  const std::string id = SubmitOk(SpecText("quarantine"), 0.0);
  double now = 0.0;
  std::optional<std::uint64_t> doomed;
  for (std::uint32_t attempt = 0; attempt < kMaxFailures; ++attempt) {
    FakeWorker crasher("crasher-" + std::to_string(attempt), transport_);
    const std::vector<Assignment> got = crasher.Ask(*scheduler_, 1, now);
    ASSERT_EQ(got.size(), 1u);
    if (!doomed) doomed = got[0].job;
    EXPECT_EQ(got[0].job, *doomed) << "the orphaned job is retried first";
    EXPECT_EQ(got[0].attempt, attempt);
    scheduler_->OnWorkerLost(crasher.id(), now);  // the crash, as the coordinator sees it
    FakeWorker restarted(crasher.id(), transport_);
    for (int repeat = 0; repeat < 3; ++repeat) {
      restarted.Tell(*scheduler_, {}, {{id, *doomed, attempt}}, now + kRoundS / 2);
    }
    EXPECT_EQ(scheduler_->counters().crash_reports, attempt + 1) << "a repeated report counts once";
    scheduler_->OnWorkerLost(restarted.id(), now + kRoundS / 2);
    now += kRoundS;
  }
  // A report from a worker that never held the job, or of an attempt it never had, is no evidence.
  FakeWorker liar("liar", transport_);
  liar.Tell(*scheduler_, {}, {{id, (*doomed + 1) % kJobs, 0}}, now);
  EXPECT_EQ(scheduler_->counters().crash_reports, kMaxFailures);

  FakeWorker good("good", transport_);
  const std::vector<Assignment> rest = RunWorker(good, now);
  EXPECT_EQ(rest.size(), kJobs - 1);
  EXPECT_FALSE(JobsOf(rest).count(*doomed)) << "a quarantined job is never handed out again";

  EXPECT_EQ(StoredState(id), "incomplete") << "a sweep with points missing never reads done";
  const std::string message = store_->Sweep(id)->message;
  EXPECT_NE(message.find("1 job"), std::string::npos) << message;
  EXPECT_NE(message.find("quarantined"), std::string::npos) << message;
  EXPECT_EQ(store_->Counts(id).done, kTotal - kJobSize);
  EXPECT_TRUE(DoneIn(id, *doomed * kJobSize, (*doomed + 1) * kJobSize).empty());

  const std::vector<store::QuarantinedJob> q = store_->Quarantined(id);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].job, *doomed);
  EXPECT_EQ(q[0].crashes, kMaxFailures);
  EXPECT_NE(q[0].error.find("crashed computing it"), std::string::npos) << q[0].error;

  const auto p = ProgressOf(id);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->state, protocol::SweepState::kIncomplete);
  EXPECT_EQ(p->quarantined_jobs, 1u);
  EXPECT_EQ(p->message, message);
}

// One identity naming many attempts of a job it crashed on: only an attempt this coordinator gave
// it counts as its own; any other claim (here an attempt never given, and after a restart any
// attempt at all, under any of its worker ids) counts once per identity and job. Alone it cannot
// reach the quarantine.
TEST_F(SchedulerTest, OneWorkerNamingManyAttemptsOfACrashCountsOnlyTheAttemptsItWasGivenPlusOneClaim) {
  const std::string id = SubmitOk(SpecText("one-liar"), 0.0);
  FakeWorker insider("insider", transport_);
  const std::vector<Assignment> got = insider.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(got.size(), 1u);
  const std::uint64_t job = got[0].job;
  scheduler_->OnWorkerLost(insider.id(), 0.1);
  FakeWorker restarted(insider.id(), transport_);
  std::vector<protocol::JobRef> claims;
  for (std::uint32_t attempt = got[0].attempt; attempt < got[0].attempt + 10; ++attempt) claims.push_back({id, job, attempt});
  restarted.Tell(*scheduler_, {}, claims, 0.2);
  EXPECT_EQ(scheduler_->counters().crash_reports, 2u) << "the attempt it was given, and one unchecked claim";
  EXPECT_TRUE(store_->Quarantined(id).empty());

  // After a restart nothing of the job's history is known: every claim is unchecked.
  Restart();
  scheduler_->Resume(10.0);
  FakeWorker after(insider.id(), transport_);
  after.Tell(*scheduler_, {}, claims, 10.1);
  EXPECT_EQ(scheduler_->counters().crash_reports, 1u) << "ten attempts named after a restart count once";
  // The same identity's other worker ids (NAME/SUFFIX: several processes of one certificate).
  for (const std::string suffix : {"/a", "/b", "/c"}) {
    FakeWorker alias(insider.id() + suffix, transport_);
    alias.Tell(*scheduler_, {}, claims, 10.2);
  }
  EXPECT_EQ(scheduler_->counters().crash_reports, 1u) << "one identity's several worker ids count once";
  EXPECT_TRUE(store_->Quarantined(id).empty());
}

// Made-up worker ids that name every job of a sweep as held and then leave, round after round:
// none of it is adopted (they never held an attempt), and their leaving counts against nothing.
TEST_F(SchedulerTest, MadeUpWorkersClaimingEveryJobAndLeavingAdoptNothingAndQuarantineNothing) {
  const std::string id = SubmitOk(SpecText("claims"), 0.0);
  std::vector<protocol::JobRef> every_job;
  for (std::uint64_t j = 0; j < kJobs; ++j) every_job.push_back({id, j, 0});
  double now = 0.0;
  for (std::uint32_t round = 0; round < 3 * kMaxFailures; ++round) {
    FakeWorker fake("made-up-" + std::to_string(round), transport_);
    fake.Tell(*scheduler_, every_job, every_job, now);  // "held", and "crashed" on each
    scheduler_->OnWorkerLost(fake.id(), now);
    now += kRoundS;
  }
  EXPECT_EQ(scheduler_->counters().adopted, 0u);
  EXPECT_EQ(scheduler_->counters().crash_reports, 0u);
  FakeWorker good("good", transport_);
  RunWorker(good, now);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Counts(id).done, kTotal);
  EXPECT_TRUE(store_->Quarantined(id).empty());
}

// A lost worker's jobs wait behind fresh ones for the grace period: a worker that was only
// paused comes back within it and answers them, so nobody computes them twice.
TEST_F(SchedulerTest, AnOrphanWaitsBehindFreshJobsForItsGraceAndItsEarlierHoldersResultsAreTaken) {
  SchedulerOptions options = DefaultOptions();
  options.orphan_grace_s = 10 * kLeaseS;
  NewScheduler(options);
  const std::string id = SubmitOk(SpecText("pause"), 0.0);
  FakeWorker paused("paused", transport_), other("other", transport_);
  const std::vector<Assignment> held = paused.Ask(*scheduler_, 2, 0.0);
  ASSERT_EQ(held.size(), 2u);
  scheduler_->OnWorkerLost(paused.id(), 0.1);  // paused past the DDS lease
  const std::vector<Assignment> fresh = other.Ask(*scheduler_, 2, 0.2);
  ASSERT_EQ(fresh.size(), 2u);
  for (const Assignment& a : fresh) EXPECT_FALSE(JobsOf(held).count(a.job)) << "an orphan in its grace went first";
  // Back from the pause: its results are taken, not refused.
  for (const Assignment& a : held) scheduler_->OnResults(Answer(a), 0.3);
  EXPECT_EQ(store_->Counts(id).done, 2 * kJobSize);
  EXPECT_EQ(scheduler_->counters().earlier_holder, 2u);
  EXPECT_EQ(scheduler_->counters().not_holder, 0u);
  double now = 0.4;
  for (const Assignment& a : fresh) scheduler_->OnResults(Answer(a), now);
  const std::vector<Assignment> rest = RunWorker(other, now);
  for (const Assignment& a : rest) EXPECT_FALSE(JobsOf(held).count(a.job)) << "job " << a.job << " computed twice";
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);
  EXPECT_EQ(ProgressOf(id)->recomputed, 0u);
}

// A worker killed and started again under its id says it has received fewer jobs than before: the
// old process's jobs are re-queued at once (it cannot compute them), not re-sent to the new one
// under their old attempts (a crash would then be reported twice for one attempt).
TEST_F(SchedulerTest, AWorkerStartedAgainUnderItsIdGetsNoneOfItsPredecessorsJobsResent) {
  SubmitOk(SpecText("again"), 0.0);
  FakeWorker old_process("w1", transport_);
  const std::vector<Assignment> held = old_process.Ask(*scheduler_, 2, 0.0);
  ASSERT_EQ(held.size(), 2u);
  old_process.Ask(*scheduler_, 0, 0.1);  // both arrived
  FakeWorker new_process("w1", transport_);
  const std::vector<Assignment> got = new_process.Ask(*scheduler_, 2, 2 * Scheduler::kResendAfterS);
  EXPECT_EQ(scheduler_->counters().resent, 0u);
  EXPECT_EQ(scheduler_->counters().reissued, 2u);
  std::vector<Assignment> fresh;
  for (const Assignment& a : got) {
    if (a.attempt != held[0].attempt || !JobsOf(held).count(a.job)) fresh.push_back(a);
  }
  EXPECT_EQ(fresh.size(), 2u) << "new attempts only";
  EXPECT_EQ(JobsOf(fresh), JobsOf(held)) << "the predecessor's jobs, first in line";
}

// A re-issued job completed by its earlier holder: the new holder is told to drop it, and its
// own (late) results are duplicates, counted as recomputed.
TEST_F(SchedulerTest, WhenAnEarlierHoldersResultsCompleteAReissuedJobTheNewHolderIsToldToDropIt) {
  const std::string id = SubmitOk(SpecText("drop"), 0.0);
  FakeWorker first("first", transport_), second("second", transport_);
  const std::vector<Assignment> a = first.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(a.size(), 1u);
  scheduler_->Tick(kLeaseS + kMargin);  // first went quiet past its lease
  const std::vector<Assignment> b = second.Ask(*scheduler_, 1, kLeaseS + 2 * kMargin);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(b[0].job, a[0].job);
  scheduler_->OnResults(Answer(a[0]), kLeaseS + 3 * kMargin);
  EXPECT_EQ(store_->Counts(id).done, kJobSize);
  ASSERT_EQ(second.drops().size(), 1u);
  EXPECT_EQ(second.drops()[0].job, b[0].job);
  EXPECT_EQ(second.drops()[0].attempt, b[0].attempt);
  EXPECT_EQ(scheduler_->counters().dropped, 1u);
  EXPECT_TRUE(first.drops().empty());
  scheduler_->OnResults(Answer(b[0]), kLeaseS + 4 * kMargin);
  EXPECT_EQ(store_->Counts(id).done, kJobSize);
  EXPECT_EQ(ProgressOf(id)->recomputed, kJobSize);
}

// 9. ------------------------------------------------------------------------------------------

TEST_F(SchedulerTest, AWorkerSilentLongerThanTheTimeoutIsDroppedAndItsJobsReissued) {
  // Leases far longer than the worker timeout, so only the timeout can re-issue anything.
  SchedulerOptions options = DefaultOptions();
  options.lease_ms = static_cast<std::uint32_t>(100 * kWorkerTimeoutS * 1000);
  NewScheduler(options);
  const std::string id = SubmitOk(SpecText("timeout"), 0.0);
  FakeWorker a("silent", transport_), b("chatty", transport_);
  const std::vector<Assignment> held = a.Ask(*scheduler_, 2, 0.0);
  ASSERT_EQ(held.size(), 2u);

  // B only says hello (no credits), just before each tick, so it is never silent for long.
  b.Ask(*scheduler_, 0, kWorkerTimeoutS - 2 * kMargin);
  scheduler_->Tick(kWorkerTimeoutS - kMargin);
  EXPECT_EQ(scheduler_->WorkersAlive(), 2u) << "not silent long enough yet";
  EXPECT_EQ(scheduler_->counters().reissued, 0u);

  b.Ask(*scheduler_, 0, kWorkerTimeoutS);
  scheduler_->Tick(kWorkerTimeoutS + kMargin);
  EXPECT_EQ(scheduler_->WorkersAlive(), 1u) << "the silent worker is dropped";
  EXPECT_EQ(scheduler_->counters().reissued, 2u);

  const std::vector<Assignment> got = b.Ask(*scheduler_, 2, kWorkerTimeoutS + 2 * kMargin);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(JobsOf(got), JobsOf(held)) << "the dropped worker's jobs come first";
  for (const Assignment& g : got) EXPECT_EQ(g.attempt, 1u);
  for (const Assignment& g : got) scheduler_->OnResults(Answer(g), kWorkerTimeoutS + 3 * kMargin);

  double now = kWorkerTimeoutS + 4 * kMargin;
  RunWorker(b, now);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Counts(id).done, kTotal);
}

// 10. -----------------------------------------------------------------------------------------

TEST_F(SchedulerTest, AfterARestartResumeAssignsOnlyTheUnfinishedWork) {
  const std::string id = SubmitOk(SpecText("restart"), 0.0);
  FakeWorker before("before", transport_);
  const std::vector<Assignment> got = before.Ask(*scheduler_, 3, 0.0);
  ASSERT_EQ(got.size(), 3u);
  // Two jobs finished, the third half done (its worker still busy with it), when the
  // coordinator goes down.
  scheduler_->OnResults(Answer(got[0]), 0.1);
  scheduler_->OnResults(Answer(got[1]), 0.1);
  const std::vector<std::uint32_t> half = {0, 1};
  scheduler_->OnResults(Answer(got[2], half, /*last=*/false), 0.1);
  const std::set<std::uint64_t> finished = {got[0].job, got[1].job};
  const std::uint64_t partial = got[2].job;
  const std::uint64_t done_before = 2 * kJobSize + half.size();
  ASSERT_EQ(store_->Counts(id).done, done_before);

  Restart();
  EXPECT_TRUE(scheduler_->Progress().empty()) << "nothing until Resume";
  scheduler_->Resume(10.0);
  const auto p = ProgressOf(id);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->state, protocol::SweepState::kRunning);
  EXPECT_EQ(p->done, done_before);
  EXPECT_EQ(p->total, kTotal);
  EXPECT_TRUE(scheduler_->HasActiveSweeps());
  scheduler_->Resume(10.0);  // a second Resume adds nothing
  EXPECT_EQ(scheduler_->Progress().size(), 1u);

  FakeWorker after("after", transport_);
  double now = 10.0;
  const std::vector<Assignment> rest = RunWorker(after, now);
  EXPECT_EQ(rest.size(), kJobs - finished.size());
  for (const Assignment& a : rest) {
    EXPECT_FALSE(finished.count(a.job)) << "finished job " << a.job << " reassigned";
    if (a.job == partial) {
      EXPECT_EQ(a.offsets, (std::vector<std::uint32_t>{2, 3})) << "only the missing points";
    } else {
      EXPECT_TRUE(a.offsets.empty()) << "job " << a.job;
    }
  }
  EXPECT_TRUE(JobsOf(rest).count(partial));

  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Counts(id).done, kTotal);
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);
  EXPECT_EQ(store_->Sweep(id)->duplicates, 0u);
  std::size_t rows = 0;
  EXPECT_EQ(Stored(id, &rows).size(), kTotal);
  EXPECT_EQ(rows, kTotal);
}

// 11. -----------------------------------------------------------------------------------------

TEST_F(SchedulerTest, ResubmittingAFinishedSpecLinksEveryPointWithoutAssigningAJob) {
  const std::string text = SpecText("reuse");
  const std::string first = SubmitOk(text, 0.0);
  FakeWorker w("w1", transport_);
  double now = 0.0;
  RunWorker(w, now);
  ASSERT_EQ(StoredState(first), "done");
  const std::size_t sent_before = transport_.log.size();

  const std::string second = SubmitOk(text, now);
  EXPECT_NE(second, first);
  EXPECT_TRUE(w.Ask(*scheduler_, kWorkerCredits, now + kRoundS).empty());
  EXPECT_EQ(transport_.log.size(), sent_before) << "no job assigned for stored points";

  EXPECT_EQ(scheduler_->counters().reused, kTotal);
  EXPECT_EQ(StoredState(second), "done");
  EXPECT_TRUE(scheduler_->IsFinished(second));
  EXPECT_EQ(store_->Counts(second).done, kTotal);
  const std::map<std::uint64_t, double> stored = Stored(second);
  ASSERT_EQ(stored.size(), kTotal);
  for (const auto& [idx, tag] : stored) EXPECT_EQ(tag, static_cast<double>(idx));
  const auto p = ProgressOf(second);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->done, kTotal);
  EXPECT_EQ(p->duplicates, 0u);
}

TEST_F(SchedulerTest, ALargerSpecOverStoredPointsAssignsOnlyTheMissingOnes) {
  const std::string first = SubmitOk(SpecText("small"), 0.0);
  FakeWorker w("w1", transport_);
  double now = 0.0;
  RunWorker(w, now);
  ASSERT_EQ(StoredState(first), "done");

  // The same 8 lines with a fifth angle: each line (job) has 4 stored points and 1 new one.
  const std::string wider = SpecText("wider", 10.0, "[5.0, 10.0, 15.0, 20.0, 25.0]");
  const SubmitResult r = scheduler_->Submit(wider, "wider.toml", now);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.jobs, kJobs);
  ASSERT_EQ(r.total, kTotal + kJobs);
  const std::vector<Assignment> rest = RunWorker(w, now);
  EXPECT_EQ(rest.size(), kJobs);
  for (const Assignment& a : rest) {
    EXPECT_EQ(a.sweep_id, r.sweep_id);
    EXPECT_EQ(a.offsets, (std::vector<std::uint32_t>{4})) << "job " << a.job;
  }
  EXPECT_EQ(scheduler_->counters().reused, kTotal);
  EXPECT_EQ(StoredState(r.sweep_id), "done");
  EXPECT_EQ(store_->Counts(r.sweep_id).done, r.total);
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);
}

TEST_F(SchedulerTest, AJobOfSeveralLinesLinksItsStoredLinesAndAssignsOnlyTheOthers) {
  // 8 k x 8 h lines of 4 angles: 4 lines per job (JobSize: a sixteenth of the lines), so with
  // every other h stored by a first sweep, each job of the second mixes stored and new lines.
  auto spec = [](const std::string& name, const std::string& h) {
    return "name = \"" + name + "\"\nmodel = \"slip\"\n[robot]\nm = 10.0\n"
           "k = [6000.0, 7000.0, 8000.0, 9000.0, 10000.0, 11000.0, 12000.0, 13000.0]\nL = 0.5\nb = 5.0\n"
           "h = " + h + "\ntheta0 = [5.0, 10.0, 15.0, 20.0]\n";
  };
  const std::string first = SubmitOk(spec("every-other-h", "[0.55, 0.65, 0.75, 0.85]"), 0.0);
  FakeWorker w("w1", transport_);
  double now = 0.0;
  RunWorker(w, now);
  ASSERT_EQ(StoredState(first), "done");
  constexpr std::uint64_t kStored = 8 * 4 * 4, kAll = 8 * 8 * 4;

  const SubmitResult r = scheduler_->Submit(spec("all-h", "[0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90]"),
                                            "all.toml", now);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.total, kAll);
  ASSERT_EQ(r.jobs, 16u);
  const std::vector<Assignment> rest = RunWorker(w, now);
  ASSERT_EQ(rest.size(), 16u) << "every job has new lines";
  for (const Assignment& a : rest) {
    ASSERT_EQ(a.end - a.begin, 16u);
    // Two of its four lines are stored: only the other two lines' 8 points are asked for, each
    // one a whole line (4 consecutive offsets).
    ASSERT_EQ(a.offsets.size(), 8u) << "job " << a.job;
    for (std::size_t i = 0; i < a.offsets.size(); i += 4) {
      EXPECT_EQ(a.offsets[i] % 4, 0u) << "job " << a.job;
      EXPECT_EQ(a.offsets[i + 3], a.offsets[i] + 3) << "job " << a.job;
    }
  }
  EXPECT_EQ(scheduler_->counters().reused, kStored);
  EXPECT_EQ(StoredState(r.sweep_id), "done");
  EXPECT_EQ(store_->Counts(r.sweep_id).done, kAll);
  EXPECT_EQ(Stored(r.sweep_id).size(), kAll);
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);
}

// 12. -----------------------------------------------------------------------------------------

TEST_F(SchedulerTest, OneWorkerAskingForOneJobAtATimeAlternatesBetweenSweeps) {
  // Different masses: no point of one sweep is a point of the other, so nothing is reused.
  const std::string one = SubmitOk(SpecText("one", 10.0), 0.0);
  const std::string two = SubmitOk(SpecText("two", 12.0), 0.0);
  FakeWorker w("w1", transport_);
  std::vector<std::string> order;
  constexpr int kAsks = 8;
  for (int i = 0; i < kAsks; ++i) {
    const std::vector<Assignment> got = w.Ask(*scheduler_, 1, 0.01 * i);
    ASSERT_EQ(got.size(), 1u) << "ask " << i;
    order.push_back(got[0].sweep_id);
  }
  for (std::size_t i = 1; i < order.size(); ++i) {
    EXPECT_NE(order[i], order[i - 1]) << "assignment " << i << " went to the same sweep";
  }
  EXPECT_EQ(std::count(order.begin(), order.end(), one), kAsks / 2);
  EXPECT_EQ(std::count(order.begin(), order.end(), two), kAsks / 2);
}

// 13. -----------------------------------------------------------------------------------------

TEST_F(SchedulerTest, MalformedResultsAreCountedAndIgnoredWithoutThrowing) {
  const std::string id = SubmitOk(SpecText("malformed"), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> got = w.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(got.size(), 1u);
  const Assignment& a = got[0];
  const ResultBatchIn good = Answer(a);

  auto expect_ignored = [&](const ResultBatchIn& bad, const std::string& what,
                            std::uint64_t malformed, std::uint64_t stale) {
    const SchedulerCounters before = scheduler_->counters();
    EXPECT_NO_THROW(scheduler_->OnResults(bad, 0.1)) << what;
    EXPECT_EQ(scheduler_->counters().malformed - before.malformed, malformed) << what;
    EXPECT_EQ(scheduler_->counters().stale - before.stale, stale) << what;
    EXPECT_EQ(store_->Counts(id).done, 0u) << what;
    EXPECT_EQ(scheduler_->counters().reissued, 0u) << what << ": a bad batch fails no job";
  };

  ResultBatchIn b = good;
  b.sweep_id = "no-such-sweep-000000";
  expect_ignored(b, "unknown sweep", 0, 1);

  b = good;
  b.job = kJobs;
  b.begin = kJobs * kJobSize;
  expect_ignored(b, "job out of range", 1, 0);

  b = good;
  b.job = std::numeric_limits<std::uint64_t>::max();
  expect_ignored(b, "huge job index", 1, 0);

  b = good;
  b.begin = a.begin + 1;
  expect_ignored(b, "wrong begin", 1, 0);

  b = good;
  b.samples = {SampleFor(a.begin, static_cast<std::uint32_t>(kJobSize))};
  expect_ignored(b, "offset beyond the job", 1, 0);

  b = good;
  b.samples = {SampleFor(a.begin, 0)};
  b.samples[0].values.pop_back();
  expect_ignored(b, "too few values", 1, 0);

  b = good;
  b.samples = {SampleFor(a.begin, 0)};
  b.samples[0].values.push_back(1.0);
  expect_ignored(b, "too many values", 1, 0);

  b = good;
  b.samples = {SampleFor(a.begin, 0, "exploded")};
  expect_ignored(b, "a search's sample in a grid sweep", 1, 0);

  b = good;
  b.samples = {SampleFor(a.begin, 0)};
  b.samples[0].values[model::SampleFieldIndex("ehat")] = std::numeric_limits<double>::quiet_NaN();
  expect_ignored(b, "NaN value", 1, 0);

  b = good;
  b.samples = {SampleFor(a.begin, 0)};
  b.samples[0].values[0] = std::numeric_limits<double>::infinity();
  expect_ignored(b, "infinite value", 1, 0);

  // Every sample bad, with last set: ignored, and not taken as "finished with points missing".
  b = good;
  for (ResultSample& s : b.samples) s = SampleFor(a.begin, s.offset, "exploded");
  expect_ignored(b, "a whole batch of bad samples", kJobSize, 0);

  // A mixed batch keeps its good samples.
  b = good;
  b.samples[1] = SampleFor(a.begin, b.samples[1].offset, "exploded");
  b.last = false;
  const std::uint64_t malformed_before = scheduler_->counters().malformed;
  EXPECT_NO_THROW(scheduler_->OnResults(b, 0.2));
  EXPECT_EQ(scheduler_->counters().malformed, malformed_before + 1);
  EXPECT_EQ(store_->Counts(id).done, kJobSize - 1);

  // The good answer still completes the job, and nothing was stored twice.
  scheduler_->OnResults(good, 0.3);
  EXPECT_EQ(store_->Counts(id).done, kJobSize);
  EXPECT_EQ(scheduler_->counters().duplicates, kJobSize - 1);
  EXPECT_TRUE(DoneIn(id, 0, a.begin).empty());
  EXPECT_TRUE(DoneIn(id, a.end, kTotal).empty());
}

// 14. -----------------------------------------------------------------------------------------

TEST_F(SchedulerTest, ACancelledSweepGetsNoMoreAssignments) {
  const std::string doomed = SubmitOk(SpecText("doomed", 10.0), 0.0);
  const std::string kept = SubmitOk(SpecText("kept", 12.0), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> first = w.Ask(*scheduler_, 2, 0.0);
  ASSERT_EQ(first.size(), 2u);
  ASSERT_EQ(std::count_if(first.begin(), first.end(),
                          [&](const Assignment& a) { return a.sweep_id == doomed; }), 1);

  std::string error;
  EXPECT_TRUE(scheduler_->Cancel(doomed, {}, error)) << error;
  EXPECT_EQ(StoredState(doomed), "cancelled");
  EXPECT_EQ(StoredState(kept), "running");

  // Its in-flight job is not re-issued when its lease runs out.
  scheduler_->Tick(kLeaseS + kMargin);
  EXPECT_EQ(scheduler_->counters().reissued, 1u) << "only the kept sweep's expired job";

  double now = kLeaseS + 2 * kMargin;
  const std::vector<Assignment> rest = RunWorker(w, now);
  EXPECT_FALSE(rest.empty());
  for (const Assignment& a : rest) EXPECT_EQ(a.sweep_id, kept) << "job " << a.job;
  EXPECT_EQ(StoredState(kept), "done");
  EXPECT_EQ(StoredState(doomed), "cancelled");
  EXPECT_EQ(store_->Counts(kept).done, kTotal);

  error.clear();
  EXPECT_FALSE(scheduler_->Cancel(doomed, {}, error)) << "cancelled twice";
  EXPECT_FALSE(error.empty());

  error.clear();
  EXPECT_FALSE(scheduler_->Cancel("nonexistent-123abc", {}, error));
  EXPECT_NE(error.find("nonexistent-123abc"), std::string::npos) << error;
}

// A cancelled sweep is still reported, as cancelled, so `hopsweep run` ends and workers hear of
// it (they drop its jobs); results that arrive late have no holder any more: dropped and counted,
// and it stays cancelled.
TEST_F(SchedulerTest, ACancelledSweepIsReportedAsCancelledAndLateResultsAreDropped) {
  const std::string id = SubmitOk(SpecText("doomed", 10.0), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> held = w.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(held.size(), 1u);
  std::string error;
  ASSERT_TRUE(scheduler_->Cancel(id, {}, error)) << error;
  const auto p = ProgressOf(id);
  ASSERT_TRUE(p) << "a cancelled sweep vanished from the progress report";
  EXPECT_EQ(p->state, protocol::SweepState::kCancelled);
  EXPECT_NE(p->message.find("cancelled with 0 of"), std::string::npos) << p->message;

  scheduler_->OnResults(Answer(held[0]), 1.0);
  EXPECT_EQ(store_->Counts(id).done, 0u) << "a cancelled sweep's job has no holder";
  EXPECT_EQ(scheduler_->counters().not_holder, 1u);
  EXPECT_EQ(ProgressOf(id)->done, 0u);
  EXPECT_EQ(ProgressOf(id)->state, protocol::SweepState::kCancelled);
  EXPECT_EQ(StoredState(id), "cancelled");
}

// A sweep that has finished cannot be cancelled: "cancel" must not turn a complete result set
// into a "cancelled" one, nor erase the message that names its quarantined jobs.
TEST_F(SchedulerTest, CancelOfAFinishedSweepIsRefusedAndKeepsItDone) {
  const std::string id = SubmitOk(SpecText("finished"), 0.0);
  FakeWorker w("w1", transport_);
  double now = 0.0;
  RunWorker(w, now);
  ASSERT_EQ(StoredState(id), "done");

  std::string error;
  EXPECT_FALSE(scheduler_->Cancel(id, {}, error));
  EXPECT_NE(error.find(id), std::string::npos) << error;
  EXPECT_EQ(StoredState(id), "done");
}

// 15. -----------------------------------------------------------------------------------------

TEST_F(SchedulerTest, AJobFinishedWithPointsMissingIsReissuedForTheMissingPointsOnly) {
  const std::string id = SubmitOk(SpecText("missing"), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> first = w.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(first.size(), 1u);
  const std::vector<std::uint32_t> some = {0, 2};
  scheduler_->OnResults(Answer(first[0], some, /*last=*/true), 0.1);
  EXPECT_EQ(scheduler_->counters().reissued, 1u);

  const std::vector<Assignment> again = w.Ask(*scheduler_, 1, 0.2);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].job, first[0].job);
  EXPECT_EQ(again[0].attempt, first[0].attempt + 1);
  EXPECT_EQ(again[0].begin, first[0].begin);
  EXPECT_EQ(again[0].end, first[0].end);
  EXPECT_EQ(again[0].offsets, (std::vector<std::uint32_t>{1, 3}));

  scheduler_->OnResults(Answer(again[0]), 0.3);
  EXPECT_EQ(DoneIn(id, first[0].begin, first[0].end).size(), kJobSize);
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);
  // The job is done: the next ask gets a different one.
  const std::vector<Assignment> next = w.Ask(*scheduler_, 1, 0.4);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_NE(next[0].job, first[0].job);
}

// ---------------------------------------------------------------------------------------------
// Found while writing the above.

// A worker counts received_jobs over its whole life (worker_node.cc), so after a coordinator
// restart (or after the scheduler dropped and re-admitted it) its first report is already
// large. Assignments still in flight must count against its credits all the same.
// A worker whose request says it has read the sweep's spec gets that sweep's assignments without
// it; others get it. A job handed back (perhaps for want of the spec) comes again with it.
TEST_F(SchedulerTest, AssignmentsLeaveTheSpecOutForAWorkerThatHasReadIt) {
  const std::string id = SubmitOk(SpecText("spec-once"), 0.0);
  FakeWorker reader("reader", transport_), fresh("fresh", transport_);
  scheduler_->OnWorkRequest({reader.info(), 1, 0, {}, {}, {}, {id}}, 0.0);
  ASSERT_EQ(transport_.log.size(), 1u);
  const Assignment bare = transport_.log[0];
  EXPECT_TRUE(bare.spec_text.empty());
  scheduler_->OnWorkRequest({fresh.info(), 1, 0, {}, {}, {}, {}}, 0.0);
  ASSERT_EQ(transport_.log.size(), 2u);
  EXPECT_FALSE(transport_.log[1].spec_text.empty());
  // The reader hands its job back: it had lost the spec after all.
  scheduler_->OnWorkRequest({reader.info(), 1, 1, {}, {{id, bare.job, bare.attempt}}, {}, {id}}, 0.1);
  EXPECT_EQ(scheduler_->counters().released, 1u);
  // Its next assignment (given in that same request, before its next one names the spec) carries it.
  ASSERT_EQ(transport_.log.size(), 3u);
  EXPECT_EQ(transport_.log[2].job, bare.job) << "handed back, first in line";
  EXPECT_FALSE(transport_.log[2].spec_text.empty());
}

// Two assignments that never reached a one-thread worker, whose jobs then ended here anyway
// (an earlier holder's late results completed them): nothing of them is in flight any more, so
// the worker's next request gets its full credits, not none for ever.
TEST_F(SchedulerTest, AssignmentsThatNeverArrivedForJobsCompletedElsewhereDoNotStarveTheWorker) {
  SubmitOk(SpecText("starve"), 0.0);
  FakeWorker first("first", transport_), second("second", transport_);
  const std::vector<Assignment> a = first.Ask(*scheduler_, 2, 0.0);
  ASSERT_EQ(a.size(), 2u);
  scheduler_->Tick(kLeaseS + kMargin);  // first went quiet past its leases: both jobs orphaned
  const std::size_t before = transport_.log.size();
  scheduler_->OnWorkRequest({second.info(), 2, 0, {}, {}, {}}, kLeaseS + 2 * kMargin);
  ASSERT_EQ(transport_.log.size(), before + 2);  // ...sent, and lost on the way
  EXPECT_EQ(JobsOf({transport_.log.begin() + before, transport_.log.end()}), JobsOf(a));
  for (const Assignment& late : a) scheduler_->OnResults(Answer(late), kLeaseS + 3 * kMargin);
  EXPECT_EQ(scheduler_->counters().dropped, 2u);
  // Still none received, none held: both credits are free.
  const std::size_t sent = transport_.log.size();
  scheduler_->OnWorkRequest({second.info(), 2, 0, {}, {}, {}}, kLeaseS + 4 * kMargin);
  std::vector<Assignment> fresh(transport_.log.begin() + sent, transport_.log.end());
  ASSERT_EQ(fresh.size(), 2u) << "the lost assignments of completed jobs still counted as in flight";
  for (const Assignment& f : fresh) {
    EXPECT_FALSE(f.drop);
    EXPECT_EQ(JobsOf(a).count(f.job), 0u) << "a completed job handed out again";
  }
}

TEST_F(SchedulerTest, InFlightAccountingHoldsForAWorkerThatReceivedJobsFromAnEarlierCoordinator) {
  SubmitOk(SpecText("veteran"), 0.0);
  FakeWorker w("veteran", transport_);
  constexpr std::uint64_t kReceivedEarlier = 5;  // jobs it got from the previous coordinator
  scheduler_->OnWorkRequest({w.info(), 2, kReceivedEarlier, {}, {}, {}}, 0.0);
  ASSERT_EQ(transport_.log.size(), 2u);
  // Asked again before the two assignments arrived: no free slot.
  scheduler_->OnWorkRequest({w.info(), 2, kReceivedEarlier, {}, {}, {}}, 0.01);
  EXPECT_EQ(transport_.log.size(), 2u) << "in-flight assignments were not counted";
}

// A quarantined job whose results then arrive after all: from a worker that never held it they
// are refused and counted; from one that held an attempt they are taken (its points were
// missing), and the job is no longer reported missing.
TEST_F(SchedulerTest, LateResultsOfAQuarantinedJobAreTakenOnlyFromAWorkerThatHeldIt) {
  const std::string id = SubmitOk(SpecText("late"), 0.0);
  double now = 0.0;
  std::vector<Assignment> lost;
  for (std::uint32_t attempt = 0; attempt < kMaxFailures; ++attempt) {
    FakeWorker crasher("crasher-" + std::to_string(attempt), transport_);
    const std::vector<Assignment> got = crasher.Ask(*scheduler_, 1, now);
    ASSERT_EQ(got.size(), 1u);
    lost.push_back(got[0]);
    scheduler_->OnWorkerLost(crasher.id(), now);
    crasher.Tell(*scheduler_, {}, {{got[0].sweep_id, got[0].job, got[0].attempt}}, now);
    scheduler_->OnWorkerLost(crasher.id(), now);
  }
  FakeWorker good("good", transport_);
  RunWorker(good, now);
  ASSERT_EQ(StoredState(id), "incomplete");
  ASSERT_EQ(ProgressOf(id)->quarantined_jobs, 1u);

  ResultBatchIn forged = Answer(lost.back());
  forged.worker.id = "stranger";
  scheduler_->OnResults(forged, now);
  EXPECT_EQ(store_->Counts(id).done, kTotal - kJobSize) << "a stranger's results were stored";
  EXPECT_EQ(scheduler_->counters().not_holder, 1u);
  EXPECT_EQ(ProgressOf(id)->recomputed, kJobSize) << "the refused samples count as computed twice";
  EXPECT_EQ(ProgressOf(id)->quarantined_jobs, 1u);

  scheduler_->OnResults(Answer(lost.front()), now);
  EXPECT_EQ(store_->Counts(id).done, kTotal);
  const auto p = ProgressOf(id);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->quarantined_jobs, 0u);
  EXPECT_EQ(p->message, "");
}

}  // namespace
}  // namespace hopsweep::coordinator

namespace hopsweep::coordinator {
namespace {

// 12. The scheduler believes no one. -----------------------------------------------------------

TEST_F(SchedulerTest, OnlyAWorkerThatHeldAnAttemptOfTheJobHasItsResultsStored) {
  const std::string id = SubmitOk(SpecText("forged"), 0.0);
  FakeWorker holder("holder", transport_), stranger("stranger", transport_);
  const std::vector<Assignment> got = holder.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(got.size(), 1u);
  // A stranger answers first, with finite nonsense, as the job's holder would address it.
  ResultBatchIn forged = Answer(got[0]);
  forged.worker.id = "stranger";
  for (ResultSample& s : forged.samples) s.values.assign(model::SampleFields().size(), 42.0);
  scheduler_->OnResults(forged, 0.1);
  // A stranger naming an attempt nobody had.
  ResultBatchIn stale = forged;
  stale.attempt = got[0].attempt + 7;
  scheduler_->OnResults(stale, 0.1);
  EXPECT_EQ(store_->Counts(id).done, 0u);
  EXPECT_EQ(scheduler_->counters().not_holder, 2u);
  // The holder's own answer is stored: the nonsense never was.
  scheduler_->OnResults(Answer(got[0]), 0.2);
  EXPECT_EQ(store_->Counts(id).done, kJobSize);
  for (const auto& [idx, tag] : Stored(id)) EXPECT_EQ(tag, static_cast<double>(idx));
}

TEST_F(SchedulerTest, ResultsOfAnotherModelVersionAreDropped) {
  const std::string id = SubmitOk(SpecText("version"), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> got = w.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(got.size(), 1u);
  ResultBatchIn other = Answer(got[0]);
  other.model_version = HOPSWEEP_MODEL_VERSION + 1;
  scheduler_->OnResults(other, 0.1);
  EXPECT_EQ(scheduler_->counters().wrong_model, 1u);
  EXPECT_EQ(store_->Counts(id).done, 0u);
}

TEST_F(SchedulerTest, AGridPointComputedAtAnotherAngleIsMalformed) {
  const std::string id = SubmitOk(SpecText("angle"), 0.0);
  FakeWorker w("w1", transport_);
  const std::vector<Assignment> got = w.Ask(*scheduler_, 1, 0.0);
  ResultBatchIn b = Answer(got[0]);
  b.samples[0].theta0_rad = 0.5;  // not the grid's angle for offset 0
  b.last = false;
  scheduler_->OnResults(b, 0.1);
  EXPECT_EQ(scheduler_->counters().malformed, 1u);
  EXPECT_EQ(store_->Counts(id).done, kJobSize - 1);
}

TEST_F(SchedulerTest, CreditsAreCappedByTheThreadsAWorkerFirstAnnounced) {
  SubmitOk(SpecText("flood"), 0.0);
  WorkerInfo greedy{"greedy", "host", "test", 1};
  scheduler_->OnWorkRequest({greedy, 4294967295u, 0, {}, {}, {}}, 0.0);  // 2^32 - 1 credits
  EXPECT_EQ(transport_.log.size(), 2u) << "one thread: one job running and one queued";
  greedy.threads = 1000;  // claiming more threads later changes nothing
  scheduler_->OnWorkRequest({greedy, 4294967295u, 2, {}, {}, {}}, 0.1);
  EXPECT_EQ(transport_.log.size(), 2u);
}

// After a coordinator restart the workers are still computing the jobs the old one gave them:
// their requests name those jobs, and the new coordinator adopts them instead of handing them
// out again, so the restart costs no duplicate work.
TEST_F(SchedulerTest, AJobAWorkerHeldAcrossARestartIsAdoptedNotComputedTwice) {
  const std::string id = SubmitOk(SpecText("adopt"), 0.0);
  FakeWorker busy("busy", transport_), idle("idle", transport_);
  const std::vector<Assignment> held = busy.Ask(*scheduler_, 2, 0.0);
  ASSERT_EQ(held.size(), 2u);
  SchedulerOptions options = DefaultOptions();
  options.adopt_window_s = 0.5;
  Restart(options);
  scheduler_->Resume(0.0);
  const std::size_t sent_before = transport_.log.size();
  // Another worker asks first, inside the window: nothing yet.
  EXPECT_TRUE(idle.Ask(*scheduler_, 2, 0.1).empty());
  std::vector<protocol::JobRef> refs;
  for (const Assignment& a : held) refs.push_back({a.sweep_id, a.job, a.attempt});
  scheduler_->OnWorkRequest({busy.info(), 0, busy.received(), refs, {}, {}}, 0.2);
  EXPECT_EQ(scheduler_->counters().adopted, 2u);
  EXPECT_EQ(transport_.log.size(), sent_before) << "an adopted job is not sent again";
  for (const Assignment& a : held) scheduler_->OnResults(Answer(a), 0.3);
  EXPECT_EQ(store_->Counts(id).done, 2 * kJobSize);
  // After the window the rest is handed out; nothing is computed twice.
  double now = 0.6;
  RunWorker(idle, now);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(scheduler_->counters().duplicates, 0u);
  EXPECT_EQ(store_->Counts(id).done, kTotal);
}

TEST_F(SchedulerTest, AStoredSpecThatNoLongerValidatesIsHeldWithItsReason) {
  const std::string big = SubmitOk(SpecText("big"), 0.0);
  const std::string small = SubmitOk(SpecText("small", 12.0, "[5.0]"), 0.0);
  SchedulerOptions options = DefaultOptions();
  options.limits.max_points = 16;  // a lower --max-points than the one it was accepted under
  Restart(options);
  scheduler_->Resume(0.0);
  EXPECT_EQ(StoredState(big), "held");
  EXPECT_NE(store_->Sweep(big)->message.find("no longer validates"), std::string::npos) << store_->Sweep(big)->message;
  const auto p = ProgressOf(big);
  ASSERT_TRUE(p) << "a held sweep is reported";
  EXPECT_EQ(p->state, protocol::SweepState::kHeld);
  // The other sweep is served.
  FakeWorker w("w1", transport_);
  double now = 0.0;
  RunWorker(w, now);
  EXPECT_EQ(StoredState(small), "done");
}

TEST_F(SchedulerTest, ASubmitResentWithItsRequestIdIsAnsweredNotRepeatedEvenAfterARestart) {
  const SubmitResult first = scheduler_->Submit(SpecText("once"), "once.toml", 0.0, {}, "client-1/r-0");
  ASSERT_TRUE(first.ok);
  Restart();
  scheduler_->Resume(0.0);
  const SubmitResult again = scheduler_->Submit(SpecText("once"), "once.toml", 0.1, {}, "client-1/r-0");
  ASSERT_TRUE(again.ok);
  EXPECT_EQ(again.sweep_id, first.sweep_id);
  EXPECT_EQ(store_->Sweeps().size(), 1u);
  const SubmitResult other = scheduler_->Submit(SpecText("once"), "once.toml", 0.2, {}, "client-1/r-1");
  EXPECT_NE(other.sweep_id, first.sweep_id) << "a new request is a new sweep";
}

TEST_F(SchedulerTest, OnlyTheOwnerOrAnAdminMayCancelASweep) {
  const SubmitResult mine = scheduler_->Submit(SpecText("mine"), "mine.toml", 0.0, {"CN=alice,OU=client", false});
  ASSERT_TRUE(mine.ok);
  EXPECT_EQ(store_->Sweep(mine.sweep_id)->owner, "CN=alice,OU=client");
  std::string error;
  EXPECT_FALSE(scheduler_->Cancel(mine.sweep_id, {"CN=mallory,OU=client", false}, error));
  EXPECT_NE(error.find("only its owner"), std::string::npos) << error;
  EXPECT_EQ(StoredState(mine.sweep_id), "running");
  EXPECT_TRUE(scheduler_->Cancel(mine.sweep_id, {"CN=root,OU=admin", true}, error)) << error;
  const SubmitResult hers = scheduler_->Submit(SpecText("hers"), "hers.toml", 0.0, {"CN=alice,OU=client", false});
  EXPECT_TRUE(scheduler_->Cancel(hers.sweep_id, {"CN=alice,OU=client", false}, error)) << error;
}

}  // namespace
}  // namespace hopsweep::coordinator

namespace hopsweep::coordinator {
namespace {

// 17. Incomplete sweeps and retry. -------------------------------------------------------------

class RetryTest : public SchedulerTest {
 protected:
  // Submits a sweep (owned by `owner`) and has one job of it crash kMaxFailures workers in a
  // row, each crash reported by the worker restarted under its id (the evidence that counts),
  // then a good worker runs the rest: the sweep ends incomplete. Returns the sweep id.
  std::string IncompleteSweep(double& now, const Requester& owner = {}) {
    const SubmitResult r = scheduler_->Submit(SpecText("retry"), "retry.toml", now, owner);
    EXPECT_TRUE(r.ok) << r.error;
    for (std::uint32_t attempt = 0; attempt < kMaxFailures; ++attempt) {
      FakeWorker crasher("crasher-" + std::to_string(attempt), transport_);
      const std::vector<Assignment> got = crasher.Ask(*scheduler_, 1, now);
      EXPECT_EQ(got.size(), 1u);
      if (!got.empty()) doomed_ = got[0].job;
      scheduler_->OnWorkerLost(crasher.id(), now);
      FakeWorker restarted(crasher.id(), transport_);
      restarted.Tell(*scheduler_, {}, {{r.sweep_id, doomed_, got.empty() ? 0 : got[0].attempt}}, now + kRoundS / 2);
      scheduler_->OnWorkerLost(restarted.id(), now + kRoundS / 2);
      now += kRoundS;
    }
    FakeWorker good("before-retry", transport_);
    RunWorker(good, now);
    scheduler_->OnWorkerLost(good.id(), now);  // gone: the jobs retried later go to the test's workers
    EXPECT_EQ(StoredState(r.sweep_id), "incomplete");
    return r.sweep_id;
  }
  std::uint64_t doomed_ = 0;
};

TEST_F(RetryTest, RetryRunsTheQuarantinedJobsAgainAndTheSweepEndsDone) {
  double now = 0.0;
  const std::string id = IncompleteSweep(now);
  ASSERT_EQ(store_->Quarantined(id).size(), 1u);

  std::string error;
  EXPECT_EQ(scheduler_->Retry(id, {}, now, error), 1u) << error;
  EXPECT_EQ(StoredState(id), "running");
  EXPECT_TRUE(store_->Quarantined(id).empty()) << "a retried job is quarantined no more";
  ASSERT_TRUE(ProgressOf(id));
  EXPECT_EQ(ProgressOf(id)->quarantined_jobs, 0u);

  // Its failure count starts again: kMaxFailures - 1 more losses do not quarantine it.
  for (std::uint32_t attempt = 0; attempt + 1 < kMaxFailures; ++attempt) {
    FakeWorker crasher("after-" + std::to_string(attempt), transport_);
    const std::vector<Assignment> got = crasher.Ask(*scheduler_, 1, now);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].job, doomed_) << "only the quarantined job runs again";
    scheduler_->OnWorkerLost(crasher.id(), now);
    now += kRoundS;
  }
  FakeWorker good("good", transport_);
  const std::vector<Assignment> rest = RunWorker(good, now);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].job, doomed_);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Sweep(id)->message, "");
  EXPECT_EQ(store_->Counts(id).done, kTotal);
  std::size_t rows = 0;
  EXPECT_EQ(Stored(id, &rows).size(), kTotal);
  EXPECT_EQ(rows, kTotal) << "every point stored once";
}

TEST_F(RetryTest, AnIncompleteSweepEndedBeforeARestartIsRetriedFromTheStore) {
  double now = 0.0;
  const std::string id = IncompleteSweep(now);
  Restart();
  scheduler_->Resume(now);
  EXPECT_FALSE(ProgressOf(id)) << "an ended sweep is not resumed";
  std::string error;
  EXPECT_EQ(scheduler_->Retry(id, {}, now, error), 1u) << error;
  FakeWorker good("good", transport_);
  const std::vector<Assignment> rest = RunWorker(good, now);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].job, doomed_);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Counts(id).done, kTotal);
}

TEST_F(RetryTest, RetryIsRefusedForAnUnknownSweepAndOneWithNothingQuarantined) {
  std::string error;
  EXPECT_EQ(scheduler_->Retry("nonexistent-123abc", {}, 0.0, error), 0u);
  EXPECT_NE(error.find("unknown sweep id nonexistent-123abc"), std::string::npos) << error;

  const std::string done = SubmitOk(SpecText("complete"), 0.0);
  FakeWorker w("w1", transport_);
  double now = 0.0;
  RunWorker(w, now);
  ASSERT_EQ(StoredState(done), "done");
  EXPECT_EQ(scheduler_->Retry(done, {}, now, error), 0u);
  EXPECT_NE(error.find("no quarantined job"), std::string::npos) << error;
  EXPECT_EQ(StoredState(done), "done");

  // Another robot: none of its points is stored already (they would be linked, and it done).
  const std::string cancelled = SubmitOk(SpecText("cancelled", 11.0), now);
  ASSERT_TRUE(scheduler_->Cancel(cancelled, {}, error)) << error;
  EXPECT_EQ(scheduler_->Retry(cancelled, {}, now, error), 0u);
  EXPECT_NE(error.find("is cancelled"), std::string::npos) << error;
  EXPECT_EQ(StoredState(cancelled), "cancelled");
}

// The cost of a fault, shown: a batch refused because its sender does not hold the job was
// computed for nothing; its samples are counted per sweep (and stored with it) beside duplicates.
TEST_F(SchedulerTest, TheSamplesOfARefusedBatchAreCountedPerSweep) {
  const std::string id = SubmitOk(SpecText("refused"), 0.0);
  FakeWorker holder("holder", transport_);
  const std::vector<Assignment> got = holder.Ask(*scheduler_, 1, 0.0);
  ASSERT_EQ(got.size(), 1u);
  ResultBatchIn stranger = Answer(got[0]);
  stranger.worker.id = "stranger";
  scheduler_->OnResults(stranger, 0.1);
  EXPECT_EQ(scheduler_->counters().not_holder, 1u);
  EXPECT_EQ(scheduler_->counters().refused_samples, kJobSize);
  ASSERT_TRUE(ProgressOf(id));
  EXPECT_EQ(ProgressOf(id)->refused_samples, kJobSize);
  store_->Flush();
  EXPECT_EQ(store_->Sweep(id)->refused_samples, kJobSize);
  scheduler_->OnResults(Answer(got[0]), 0.2);  // the holder's: stored, and a copy of it is a duplicate
  scheduler_->OnResults(Answer(got[0]), 0.3);
  EXPECT_EQ(ProgressOf(id)->duplicates, kJobSize);
  EXPECT_EQ(ProgressOf(id)->refused_samples, kJobSize) << "a duplicate is not a refusal";
  Restart();
  scheduler_->Resume(0.4);
  EXPECT_EQ(ProgressOf(id)->refused_samples, kJobSize) << "kept across a restart";
}

TEST_F(RetryTest, OnlyTheOwnerOrAnAdminMayRetryASweep) {
  double now = 0.0;
  const std::string id = IncompleteSweep(now, {"CN=alice,OU=client", false});
  std::string error;
  EXPECT_EQ(scheduler_->Retry(id, {"CN=mallory,OU=client", false}, now, error), 0u);
  EXPECT_NE(error.find("only its owner or an admin may retry"), std::string::npos) << error;
  EXPECT_EQ(StoredState(id), "incomplete");
  EXPECT_EQ(store_->Quarantined(id).size(), 1u) << "a refused retry changes nothing";
  EXPECT_EQ(scheduler_->Retry(id, {"CN=root,OU=admin", true}, now, error), 1u) << error;
  EXPECT_EQ(StoredState(id), "running");
}

// [verify] ----------------------------------------------------------------------------------
// A fraction of jobs computed a second time by another worker and compared bit for bit
// (coordinator/scheduler_verify.cc).

// The liar's change: half a unit on the tag, so a stored lie shows in Stored() (honest tags are
// whole numbers, the point's idx).
constexpr double kLie = 0.5;

class VerifyTest : public SchedulerTest {
 protected:
  static std::string VerifiedSpec(const std::string& name, double fraction) {
    return SpecText(name) + "[verify]\nfraction = " + std::to_string(fraction) + "\n";
  }
  // Asks once with room for every job and answers all it got; a liar changes one value of each
  // batch. Returns what it got.
  std::vector<Assignment> Round(FakeWorker& worker, double now, bool lie = false) {
    const std::vector<Assignment> got = worker.Ask(*scheduler_, kFakeThreads + 1, now);
    for (const Assignment& a : got) {
      ResultBatchIn b = Answer(a);
      if (lie) b.samples[0].values[model::SampleFieldIndex(kTagField)] += kLie;
      scheduler_->OnResults(b, now);
    }
    return got;
  }
  // One verifications row per job, each with this outcome, these workers and this many points
  // differing.
  void ExpectEveryJobRecorded(const std::string& id, store::VerifyOutcome outcome, const std::string& stored_by,
                              const std::string& checked_by, std::uint64_t differing = 0) {
    const std::vector<store::VerificationRow> rows = store_->Verifications(id);
    EXPECT_EQ(rows.size(), kJobs);
    for (const store::VerificationRow& row : rows) {
      EXPECT_EQ(row.outcome, outcome) << "job " << row.job;
      EXPECT_EQ(row.stored_by, stored_by) << "job " << row.job;
      EXPECT_EQ(row.checked_by, checked_by) << "job " << row.job;
      EXPECT_EQ(row.differing, differing) << "job " << row.job;
    }
  }
  // Whether every stored tag is its point's idx (no lie stored), and all kTotal are stored.
  bool AllHonest(const std::string& id) {
    const std::map<std::uint64_t, double> stored = Stored(id);
    if (stored.size() != kTotal) return false;
    return std::all_of(stored.begin(), stored.end(), [](const auto& kv) { return kv.second == static_cast<double>(kv.first); });
  }
};

TEST(VerifyPick, TheChoiceIsFixedByTheSweepAndTheJobAndKeepsTheFraction) {
  EXPECT_FALSE(spec::IsVerifiedJob("s-1", 3, 0.0));
  EXPECT_TRUE(spec::IsVerifiedJob("s-1", 3, 1.0));
  // 10^5 jobs at 1 %: the count is binomial, sigma = sqrt(n p (1-p)) ~ 31; 5 sigma either side.
  constexpr std::uint64_t kJobsPicked = 100000;
  std::uint64_t picked = 0, same = 0, other_sweep = 0;
  for (std::uint64_t j = 0; j < kJobsPicked; ++j) {
    const bool here = spec::IsVerifiedJob("paper-abc123", j, 0.01);
    picked += here;
    same += here == spec::IsVerifiedJob("paper-abc123", j, 0.01);
    other_sweep += here && spec::IsVerifiedJob("paper-abc124", j, 0.01);
  }
  EXPECT_NEAR(static_cast<double>(picked), 1000.0, 5 * 31.5);
  EXPECT_EQ(same, kJobsPicked) << "the same sweep and job are always chosen alike (a restart chooses the same)";
  EXPECT_LT(other_sweep, 40u) << "another sweep's choice is independent (~10 in common expected)";
}

TEST_F(VerifyTest, ASecondCopyByAnotherWorkerIsComparedAndTheSweepWaitsForIt) {
  const std::string id = SubmitOk(VerifiedSpec("checked", 1.0), 0.0);
  FakeWorker w1("w1", transport_), w2("w2", transport_);
  EXPECT_EQ(Round(w1, 0.1).size(), kJobs);
  EXPECT_EQ(StoredState(id), "running") << "stored, not yet checked";
  EXPECT_TRUE(Round(w1, 0.2).empty()) << "a worker never checks its own results";
  const std::vector<Assignment> checks = Round(w2, 0.3);
  ASSERT_EQ(checks.size(), kJobs);
  for (const Assignment& a : checks) EXPECT_TRUE(a.offsets.empty()) << "a check computes the whole job";
  EXPECT_EQ(scheduler_->counters().verified, kJobs);
  EXPECT_EQ(scheduler_->counters().verify_mismatches, 0u);
  EXPECT_EQ(scheduler_->counters().verify_samples, kTotal);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_TRUE(AllHonest(id));
  ExpectEveryJobRecorded(id, store::VerifyOutcome::kMatch, "w1", "w2");
}

TEST_F(VerifyTest, ALieIsCaughtBothCopiesAreDiscardedAndAThirdWorkerComputesTheJob) {
  const std::string id = SubmitOk(VerifiedSpec("lied", 1.0), 0.0);
  FakeWorker liar("liar", transport_), w2("w2", transport_), w3("w3", transport_);
  EXPECT_EQ(Round(liar, 0.1, /*lie=*/true).size(), kJobs);
  EXPECT_FALSE(AllHonest(id)) << "the lie is stored until it is checked";
  EXPECT_EQ(Round(w2, 0.2).size(), kJobs);  // the checks
  EXPECT_EQ(scheduler_->counters().verify_mismatches, kJobs);
  EXPECT_EQ(store_->Counts(id).done, 0u) << "the lying copies are discarded";
  EXPECT_TRUE(Round(liar, 0.3).empty()) << "neither worker of a mismatch computes the job again";
  EXPECT_TRUE(Round(w2, 0.4).empty());
  EXPECT_EQ(Round(w3, 0.5).size(), kJobs);
  EXPECT_EQ(StoredState(id), "done") << "the third copy is stored unchecked";
  EXPECT_TRUE(AllHonest(id));
  ExpectEveryJobRecorded(id, store::VerifyOutcome::kMismatch, "liar", "w2", /*differing=*/1);
  // The liar's batches written again (as a worker does for 5 s) are refused, not stored.
  const std::uint64_t refused = scheduler_->counters().not_holder;
  ResultBatchIn again = Answer(transport_.log[0]);  // the liar's first assignment
  again.samples[0].values[model::SampleFieldIndex(kTagField)] += kLie;
  scheduler_->OnResults(again, 0.6);
  EXPECT_EQ(scheduler_->counters().not_holder, refused + 1);
  EXPECT_TRUE(AllHonest(id));
}

TEST_F(VerifyTest, WithoutVerificationTheLieIsStored) {
  // The harm the checks above prevent: the same liar, no [verify].
  const std::string id = SubmitOk(VerifiedSpec("unchecked", 0.0), 0.0);
  FakeWorker liar("liar", transport_);
  EXPECT_EQ(Round(liar, 0.1, /*lie=*/true).size(), kJobs);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_FALSE(AllHonest(id));
  EXPECT_EQ(Stored(id).at(0), kLie);
  EXPECT_EQ(scheduler_->counters().verify_samples, 0u);
}

TEST_F(VerifyTest, AnOpenCheckIsOpenAgainAfterARestart) {
  const std::string id = SubmitOk(VerifiedSpec("restarted", 1.0), 0.0);
  FakeWorker w1("w1", transport_), w2("w2", transport_);
  EXPECT_EQ(Round(w1, 0.1).size(), kJobs);
  Restart();
  scheduler_->Resume(0.2);
  EXPECT_EQ(StoredState(id), "running");
  EXPECT_TRUE(Round(w1, 0.3).empty()) << "who stored each job is read back from the store";
  EXPECT_EQ(Round(w2, 0.4).size(), kJobs);
  EXPECT_EQ(StoredState(id), "done");
  EXPECT_EQ(store_->Verifications(id).size(), kJobs);
}

TEST_F(VerifyTest, ACheckWhoseWorkerIsLostGoesToAnotherWorker) {
  const std::string id = SubmitOk(VerifiedSpec("lost-check", 1.0), 0.0);
  FakeWorker w1("w1", transport_), w2("w2", transport_), w3("w3", transport_);
  EXPECT_EQ(Round(w1, 0.1).size(), kJobs);
  EXPECT_EQ(w2.Ask(*scheduler_, kFakeThreads + 1, 0.2).size(), kJobs);  // the checks, never answered
  EXPECT_TRUE(Round(w3, 0.3).empty()) << "every check is held";
  scheduler_->OnWorkerLost("w2", 0.4);
  scheduler_->Tick(0.4);
  EXPECT_EQ(Round(w3, 0.5).size(), kJobs) << "the lost worker's checks go to another";
  EXPECT_EQ(StoredState(id), "done");
  ExpectEveryJobRecorded(id, store::VerifyOutcome::kMatch, "w1", "w3");
}

TEST_F(VerifyTest, ADistrustedWorkersResultsAreNotReused) {
  FakeWorker liar("liar", transport_), w2("w2", transport_);
  const std::string first = SubmitOk(SpecText("first"), 0.0);
  EXPECT_EQ(Round(liar, 0.1, /*lie=*/true).size(), kJobs);
  const std::string linked = SubmitOk(SpecText("linked"), 0.2);
  EXPECT_TRUE(Round(w2, 0.3).empty()) << "before: every point is reused from the liar's sweep";
  EXPECT_EQ(scheduler_->counters().reused, kTotal);
  const store::ResultsStore::DistrustOutcome out = store_->DistrustWorker("liar", "test");
  EXPECT_EQ(out.points, kTotal);
  EXPECT_FALSE(out.already);
  EXPECT_TRUE(store_->DistrustWorker("liar", "again").already);
  scheduler_->OnWorkerLost("liar", 0.35);  // gone: it would otherwise take the fresh sweep's jobs first
  const std::string fresh = SubmitOk(SpecText("fresh"), 0.4);
  EXPECT_EQ(Round(w2, 0.5).size(), kJobs) << "after: computed again";
  EXPECT_EQ(scheduler_->counters().reused, kTotal);
  EXPECT_TRUE(AllHonest(fresh));
  EXPECT_FALSE(AllHonest(first)) << "a distrusted worker's points stay with the sweep that stored them";
  (void)linked;
}

}  // namespace
}  // namespace hopsweep::coordinator
