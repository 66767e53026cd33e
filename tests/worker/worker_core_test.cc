#include "worker/worker_core.h"

#include <algorithm>

#include <gtest/gtest.h>

// The worker's bookkeeping without DDS or threads: credits, copies, ended sweeps, hand-back on
// stop, heartbeats and idle time.

namespace hopsweep::worker {
namespace {

constexpr const char* kCoordinator = "coordinator-a";

protocol::Assignment Job(const std::string& sweep, std::uint64_t job, std::uint32_t attempt = 0,
                         const std::string& worker = "w1") {
  return {worker, sweep, job, attempt, job * 10, job * 10 + 10, {}, "spec", 30000, false};
}

protocol::WorkerInfo Info() { return {"w1", "host", "test", 2}; }

TEST(WorkerCoreTest, CreditsAreOneJobPerThreadPlusOneQueued) {
  WorkerCore core("w1", 2, 0.0);
  EXPECT_EQ(core.NextRequest(Info()).credits, 3u);
  ASSERT_EQ(core.Admit(Job("s", 0), kCoordinator), Admission::kQueued);
  ASSERT_EQ(core.Admit(Job("s", 1), kCoordinator), Admission::kQueued);
  EXPECT_EQ(core.NextRequest(Info()).credits, 1u);
  ASSERT_TRUE(core.StartNext());  // running jobs count as much as queued ones
  EXPECT_EQ(core.NextRequest(Info()).credits, 1u);
  ASSERT_EQ(core.Admit(Job("s", 2), kCoordinator), Admission::kQueued);
  ASSERT_EQ(core.Admit(Job("s", 3), kCoordinator), Admission::kQueued);
  EXPECT_EQ(core.NextRequest(Info()).credits, 0u) << "never negative";
  EXPECT_EQ(core.received(), 4u);
}

// A sweep's spec travels with its assignments until the worker's requests say it has read it;
// then they leave it out. One that comes without a spec this worker has (the coordinator trusted
// a request of a process before this one) is handed back, so it comes again with the spec.
TEST(WorkerCoreTest, ASpecIsNamedOnceReadAndAnAssignmentWithoutAKnownSpecIsHandedBack) {
  WorkerCore core("w1", 1, 0.0);
  protocol::Assignment bare = Job("s", 1);
  bare.spec_text.clear();
  EXPECT_EQ(core.Admit(bare, kCoordinator), Admission::kReleased);
  EXPECT_EQ(core.received(), 1u) << "received, then handed back";
  protocol::WorkRequest r = core.NextRequest(Info());
  ASSERT_EQ(r.released.size(), 1u);
  EXPECT_EQ(r.released[0].job, 1u);
  EXPECT_TRUE(r.specs.empty());

  ASSERT_EQ(core.Admit(Job("s", 2), kCoordinator), Admission::kQueued);
  core.NoteSpec("s");  // the node read it when the job started
  core.NoteSpec("t");
  r = core.NextRequest(Info());
  EXPECT_EQ(r.specs, (std::vector<std::string>{"t", "s"})) << "latest first";
  protocol::Assignment later = Job("s", 3);
  later.spec_text.clear();
  EXPECT_EQ(core.Admit(later, kCoordinator), Admission::kQueued);
  core.EndSweep("t", 1.0);
  EXPECT_EQ(core.NextRequest(Info()).specs, std::vector<std::string>{"s"}) << "an ended sweep is not named";
}

// A worker that serves for months reads thousands of specs: it keeps the kKeptSpecs used most
// recently, ended sweeps' going first, never one of a job it holds, and the one it forgets is
// no longer named (so that sweep's next assignment brings its spec again).
TEST(WorkerCoreTest, SpecsAreKeptUpToABoundLeastRecentlyUsedFirstOutButNeverOneInUse) {
  using Names = std::vector<std::string>;
  WorkerCore core("w1", 1, 0.0);
  const std::size_t n = WorkerCore::kKeptSpecs;
  for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(core.NoteSpec("s" + std::to_string(i)).empty());
  ASSERT_EQ(core.Admit(Job("s0", 0), kCoordinator), Admission::kQueued);  // s0 has a job here
  EXPECT_TRUE(core.NoteSpec("s1").empty()) << "used again: nothing forgotten";
  EXPECT_EQ(core.NoteSpec("new-1"), Names{"s2"}) << "s0 is in use and s1 was just used";
  EXPECT_FALSE(core.HasSpec("s2"));
  EXPECT_TRUE(core.HasSpec("s0"));
  EXPECT_TRUE(core.HasSpec("s1"));
  const protocol::WorkRequest r = core.NextRequest(Info());
  EXPECT_EQ(r.specs.size(), n);
  EXPECT_EQ(r.specs.front(), "new-1");
  EXPECT_EQ(std::count(r.specs.begin(), r.specs.end(), "s2"), 0) << "a forgotten spec is not named";
  ASSERT_TRUE(core.StartNext());  // s0's job now runs: still in use
  EXPECT_EQ(core.NoteSpec("new-2"), Names{"s3"});
  EXPECT_TRUE(core.HasSpec("s0"));
  core.EndSweep("s40", 1.0);
  EXPECT_EQ(core.NoteSpec("new-3"), Names{"s40"}) << "an ended sweep's spec goes first";
  protocol::Assignment bare = Job("s2", 5);
  bare.spec_text.clear();
  EXPECT_EQ(core.Admit(bare, kCoordinator), Admission::kReleased) << "comes again with its spec";
}

// Over the bound while every kept spec has a job here, the worker comes back to it as soon as
// those jobs end, not one spec per new sweep.
TEST(WorkerCoreTest, SpecsBeyondTheBoundAreForgottenOnceTheirJobsEnd) {
  WorkerCore core("w1", 300, 0.0);  // room for a job of every kept sweep and more
  const std::size_t n = WorkerCore::kKeptSpecs;
  for (std::size_t i = 0; i < n + 3; ++i) {
    const std::string s = "s" + std::to_string(i);
    ASSERT_EQ(core.Admit(Job(s, 0), kCoordinator), Admission::kQueued);
    EXPECT_TRUE(core.NoteSpec(s).empty()) << "every kept spec has a job: none can go";
  }
  for (std::size_t i = 0; i < n + 3; ++i) {
    const std::optional<HeldJob> job = core.StartNext();
    ASSERT_TRUE(job);
    core.Finish(*job, 1.0);
  }
  EXPECT_EQ(core.NoteSpec("next").size(), 4u) << "back to the bound at once";
  EXPECT_EQ(core.NextRequest(Info()).specs.size(), std::min(n, protocol::kMaxNamedSpecs));
}

TEST(WorkerCoreTest, ACopyIsIgnoredButTheSameJobFromAnotherCoordinatorIsNot) {
  WorkerCore core("w1", 1, 0.0);
  EXPECT_EQ(core.Admit(Job("s", 0, 0), kCoordinator), Admission::kQueued);
  EXPECT_EQ(core.Admit(Job("s", 0, 0), kCoordinator), Admission::kCopy);
  EXPECT_EQ(core.Admit(Job("s", 0, 1), kCoordinator), Admission::kQueued) << "a new attempt";
  // A restarted coordinator (a new participant, once the old one has left) numbers attempts
  // from 0 again: the same (job, attempt) from it is not a copy.
  core.Unbind(kCoordinator);
  EXPECT_EQ(core.Admit(Job("s", 0, 0), "coordinator-b"), Admission::kQueued);
  EXPECT_EQ(core.received(), 3u);
  EXPECT_EQ(core.queued(), 3u);
}

TEST(WorkerCoreTest, AnotherWorkersAssignmentIsIgnoredAndCounted) {
  WorkerCore core("w1", 1, 0.0);
  EXPECT_EQ(core.Admit(Job("s", 0, 0, "w2"), kCoordinator), Admission::kNotForMe);
  EXPECT_EQ(core.ignored(), 1u);
  EXPECT_EQ(core.received(), 0u);
  EXPECT_EQ(core.queued(), 0u);
}

TEST(WorkerCoreTest, AnEndedSweepsQueuedJobsAreDroppedAndLaterOnesRefused) {
  WorkerCore core("w1", 1, 0.0);
  core.Admit(Job("a", 0), kCoordinator);
  core.Admit(Job("b", 0), kCoordinator);
  core.Admit(Job("a", 1), kCoordinator);
  const std::uint64_t ends = core.sweeps_ended();
  EXPECT_EQ(core.EndSweep("a", 1.0), 2u);
  EXPECT_NE(core.sweeps_ended(), ends) << "running jobs look their sweep up when this changes";
  EXPECT_TRUE(core.HasEnded("a"));
  EXPECT_FALSE(core.HasEnded("b"));
  EXPECT_EQ(core.EndSweep("a", 1.5), 0u) << "repeats change nothing";
  EXPECT_EQ(core.Admit(Job("a", 2), kCoordinator), Admission::kEnded);
  const auto next = core.StartNext();
  ASSERT_TRUE(next);
  EXPECT_EQ(next->assignment.sweep_id, "b");
}

// `hopsweep retry`: a sweep that ended incomplete runs again, and its new assignments (and a
// re-sent copy of one refused while it had ended) are taken.
TEST(WorkerCoreTest, AReopenedSweepsAssignmentsAreTakenAgain) {
  WorkerCore core("w1", 1, 0.0);
  core.EndSweep("a", 1.0);
  EXPECT_EQ(core.Admit(Job("a", 3, 4), kCoordinator), Admission::kEnded);
  EXPECT_EQ(core.received(), 0u) << "refused, so the coordinator sends it again";
  core.ReopenSweep("a");
  EXPECT_FALSE(core.HasEnded("a"));
  EXPECT_EQ(core.Admit(Job("a", 3, 4), kCoordinator), Admission::kQueued);
  core.ReopenSweep("b");  // never ended: nothing changes
  EXPECT_EQ(core.EndSweep("a", 2.0), 1u) << "it can end again";
}

TEST(WorkerCoreTest, RequestsNameEveryHeldJobForTheirLeases) {
  WorkerCore core("w1", 2, 0.0);
  core.Admit(Job("s", 0), kCoordinator);
  core.Admit(Job("s", 1, 3), kCoordinator);
  const auto running = core.StartNext();
  const protocol::WorkRequest r = core.NextRequest(Info());
  ASSERT_EQ(r.held.size(), 2u);
  EXPECT_EQ(r.held[0], (protocol::JobRef{"s", 0, 0}));  // running
  EXPECT_EQ(r.held[1], (protocol::JobRef{"s", 1, 3}));  // queued
  core.Finish(*running, 1.0);
  EXPECT_EQ(core.NextRequest(Info()).held, (std::vector<protocol::JobRef>{{"s", 1, 3}}));
}

TEST(WorkerCoreTest, StoppingHandsBackQueuedJobsOnceAndTakesNoMore) {
  WorkerCore core("w1", 1, 0.0);
  core.Admit(Job("s", 0), kCoordinator);
  core.Admit(Job("s", 1), kCoordinator);
  const auto running = core.StartNext();
  core.Stop(2.0);
  EXPECT_TRUE(core.stopping());
  EXPECT_EQ(core.Admit(Job("s", 2), kCoordinator), Admission::kReleased) << "in flight when we stopped";
  protocol::WorkRequest r = core.NextRequest(Info());
  EXPECT_EQ(r.credits, 0u);
  EXPECT_EQ(r.released, (std::vector<protocol::JobRef>{{"s", 1, 0}, {"s", 2, 0}}));
  EXPECT_EQ(r.held, (std::vector<protocol::JobRef>{{"s", 0, 0}})) << "the running job stays leased";
  EXPECT_TRUE(core.NextRequest(Info()).released.empty()) << "handed back once";
  EXPECT_FALSE(core.StartNext());
  core.Finish(*running, 3.0);
  EXPECT_FALSE(core.busy());
}

TEST(WorkerCoreTest, IdleTimeStartsWhenTheLastJobEnds) {
  WorkerCore core("w1", 1, 5.0);
  EXPECT_EQ(core.idle_since(), 5.0) << "idle since creation";
  core.Admit(Job("s", 0), kCoordinator);
  const auto job = core.StartNext();
  core.Finish(*job, 9.0);
  EXPECT_EQ(core.idle_since(), 9.0);
  core.Admit(Job("s", 1), kCoordinator);
  core.Admit(Job("t", 0), kCoordinator);
  const auto a = core.StartNext();
  core.Finish(*a, 11.0);
  EXPECT_EQ(core.idle_since(), 9.0) << "still one queued: not idle";
  core.EndSweep("t", 12.0);
  EXPECT_EQ(core.idle_since(), 12.0) << "the ended sweep's job was the last one";
  core.CoordinatorAppeared(20.0);
  EXPECT_EQ(core.idle_since(), 20.0) << "a coordinator that appears restarts the idle clock";
  core.Admit(Job("s", 2), kCoordinator);
  core.CoordinatorAppeared(25.0);
  EXPECT_EQ(core.idle_since(), 20.0) << "not while busy";
}

}  // namespace
}  // namespace hopsweep::worker

namespace hopsweep::worker {
namespace {

// A worker believes only the coordinator it serves: another participant's assignments are
// ignored (and counted) until that coordinator has left the domain.
TEST(WorkerCoreTest, AssignmentsFromAnotherThanTheBoundCoordinatorAreIgnored) {
  WorkerCore core("w1", 2, 0.0);
  EXPECT_TRUE(core.FromBound("anyone")) << "unbound: the first coordinator binds it";
  ASSERT_EQ(core.Admit(Job("s", 0), kCoordinator), Admission::kQueued);
  EXPECT_EQ(core.bound(), kCoordinator);
  EXPECT_EQ(core.Admit(Job("s", 1), "intruder"), Admission::kNotBound);
  EXPECT_EQ(core.ignored(), 1u);
  EXPECT_EQ(core.queued(), 1u);
  EXPECT_FALSE(core.FromBound("intruder")) << "its progress (a forged cancel) is ignored too";
  core.Unbind("intruder");
  EXPECT_EQ(core.bound(), kCoordinator) << "only the bound one's leaving unbinds";
  core.Unbind(kCoordinator);
  EXPECT_EQ(core.Admit(Job("s", 2), "coordinator-b"), Admission::kQueued) << "a restarted coordinator binds it";
}

// Another holder's results completed a job: a queued copy is forgotten, a running one is told
// to stop (Stopped) and its slot is free once it ends; neither counts as a job received.
TEST(WorkerCoreTest, ADropForgetsAQueuedJobAndStopsARunningOne) {
  WorkerCore core("w1", 1, 0.0);
  core.Admit(Job("s", 0), kCoordinator);
  core.Admit(Job("s", 1), kCoordinator);
  const std::optional<HeldJob> running = core.StartNext();
  ASSERT_TRUE(running);
  const std::uint64_t ends = core.sweeps_ended();
  protocol::Assignment drop_queued = Job("s", 1);
  drop_queued.drop = true;
  EXPECT_EQ(core.Admit(drop_queued, kCoordinator), Admission::kDropped);
  EXPECT_EQ(core.queued(), 0u);
  EXPECT_EQ(core.sweeps_ended(), ends) << "nothing running to stop";
  protocol::Assignment drop_other_attempt = Job("s", 0, 5);
  drop_other_attempt.drop = true;
  core.Admit(drop_other_attempt, kCoordinator);
  EXPECT_FALSE(core.Stopped({"s", 0, 0})) << "a drop names one attempt";
  protocol::Assignment drop_running = Job("s", 0);
  drop_running.drop = true;
  EXPECT_EQ(core.Admit(drop_running, "coordinator-restarted"), Admission::kNotBound);
  EXPECT_EQ(core.Admit(drop_running, kCoordinator), Admission::kDropped);
  EXPECT_TRUE(core.Stopped({"s", 0, 0}));
  EXPECT_GT(core.sweeps_ended(), ends) << "the running job looks itself up again";
  core.Finish(*running, 1.0);
  EXPECT_FALSE(core.busy());
  EXPECT_EQ(core.received(), 2u);
  EXPECT_EQ(core.NextRequest(Info()).credits, 2u);
}

// A crash recorded by the previous process is named in the requests: from the first one, and
// for kCrashReports requests once a coordinator has assigned work (it is heard by then).
TEST(WorkerCoreTest, ACrashIsReportedInTheRequestsForAWhileOnceACoordinatorAssigns) {
  WorkerCore core("w1", 1, 0.0);
  EXPECT_TRUE(core.NextRequest(Info()).crashed.empty());
  core.ReportCrash({"s", 3, 2});
  for (int i = 0; i < 100; ++i) {
    const protocol::WorkRequest r = core.NextRequest(Info());
    ASSERT_EQ(r.crashed.size(), 1u) << "no coordinator has assigned yet: request " << i;
    EXPECT_EQ(r.crashed[0], (protocol::JobRef{"s", 3, 2}));
  }
  core.Admit(Job("s", 0), kCoordinator);
  int reports = 0;
  for (int i = 0; i < 100; ++i) reports += static_cast<int>(core.NextRequest(Info()).crashed.size());
  EXPECT_GT(reports, 1) << "repeated past a lost message";
  EXPECT_LT(reports, 100) << "not for ever";
}

}  // namespace
}  // namespace hopsweep::worker
