#include "core/store/results_store.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <sqlite3.h>
#include <stdlib.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/spec/point_key.h"
#include "core/spec/sweep_spec.h"
#include "core/store/sqlite.h"
#include "core/store/where_filter.h"
#include "tests/scratch_dir.h"
#include "tests/test_tolerances.h"
#include "core/model/sample_fields.h"

namespace hopsweep::store {
namespace {

using hopsweep::testing::kRoundOff;

using ScratchDir = hopsweep::testing::ScratchDir;  // tests/scratch_dir.h

spec::SweepSpec Example(const std::string& name) {
  return spec::LoadSpecFile(std::string(HOPSWEEP_SOURCE_DIR) + "/examples/" + name, {});
}

// Who computed the test batches.
const Provenance kWorker{"worker-7", "host-a", "0.1.0"};

// Point `idx` of `spec`, as the coordinator records it, with made-up outputs: every field is
// idx + field / 100, and ehat is `ehat`.
RecordedSample MakeSample(const spec::SweepSpec& spec, std::uint64_t idx,
                          const std::string& status = "ok", double ehat = 5.0) {
  const spec::Point point = spec::PointAt(spec, idx);
  RecordedSample s;
  s.idx = idx;
  s.params = point.params;
  s.gait = point.gait;
  s.status = *model::ParseSampleStatus(status);
  s.message = status == "ok" ? "" : "why: " + status;
  for (std::size_t f = 0; f < model::SampleFields().size(); ++f) {
    s.values.push_back(static_cast<double>(idx) + static_cast<double>(f) / 100.0);
  }
  s.values[model::SampleFieldIndex("ehat")] = ehat;
  s.wall_time_us = 123.5;
  return s;
}

SweepRow MakeSweep(const std::string& id, const spec::SweepSpec& spec, double created_at) {
  SweepRow row;
  row.id = id;
  row.name = spec.name;
  row.spec_text = spec.text;
  row.state = protocol::SweepState::kRunning;
  row.total = spec.total_points;
  row.job_size = 51;
  row.created_at = created_at;
  return row;
}

using Rows = std::vector<std::vector<ResultsStore::Cell>>;

Rows QueryAll(ResultsStore& store, const std::string& sweep, const SqlFilter& filter = {}) {
  Rows rows;
  store.Query(sweep, filter, [&](const std::vector<ResultsStore::Cell>& row) { rows.push_back(row); });
  return rows;
}

double Number(const ResultsStore::Cell& cell) {
  if (!cell) throw std::runtime_error("NULL where a number was expected");
  return std::get<double>(*cell);
}

std::string Text(const ResultsStore::Cell& cell) {
  if (!cell) throw std::runtime_error("NULL where a text was expected");
  return std::get<std::string>(*cell);
}

std::vector<std::uint64_t> Indices(const Rows& rows) {
  std::vector<std::uint64_t> idx;
  for (const auto& row : rows) idx.push_back(static_cast<std::uint64_t>(Number(row[0])));
  return idx;
}

class ResultsStoreTest : public ::testing::Test {
 protected:
  std::string DbPath() const { return dir_.path() + "/results.db"; }
  ScratchDir dir_;
  spec::SweepSpec fig3_ = Example("paper-fig3.toml");
  spec::SweepSpec fig6_ = Example("paper-fig6.toml");
};

// ---------------------------------------------------------------------------------------------
// Sweeps.

TEST_F(ResultsStoreTest, CreateListAndGetSweeps) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  EXPECT_TRUE(store.Sweeps().empty());
  store.CreateSweep(MakeSweep("b-second", fig6_, 2000.0));
  store.CreateSweep(MakeSweep("a-first", fig3_, 1000.0));

  const std::vector<SweepRow> sweeps = store.Sweeps();
  ASSERT_EQ(sweeps.size(), 2u);
  EXPECT_EQ(sweeps[0].id, "a-first");  // by creation time
  EXPECT_EQ(sweeps[1].id, "b-second");

  const std::optional<SweepRow> a = store.Sweep("a-first");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->name, "paper-fig3");
  EXPECT_EQ(a->spec_text, fig3_.text);
  EXPECT_EQ(a->state, protocol::SweepState::kRunning);
  EXPECT_EQ(a->total, 204u);
  EXPECT_EQ(a->job_size, 51u);
  EXPECT_EQ(a->created_at, 1000.0);
  EXPECT_EQ(a->finished_at, 0.0);
  EXPECT_EQ(a->duplicates, 0u);
  EXPECT_EQ(a->message, "");
  EXPECT_FALSE(store.Sweep("no-such-sweep").has_value());
}

TEST_F(ResultsStoreTest, CreateSweepWithoutTimeIsStampedNow) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 0.0));
  // Any time after 2020-01-01 is "now" for this purpose; 0 would mean it was not stamped.
  EXPECT_GT(store.Sweep("s")->created_at, 1577836800.0);
}

TEST_F(ResultsStoreTest, DuplicateSweepIdIsRejected) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  EXPECT_THROW(store.CreateSweep(MakeSweep("s", fig6_, 2000.0)), StoreError);
  EXPECT_EQ(store.Sweep("s")->name, "paper-fig3");
}

TEST_F(ResultsStoreTest, SetStateRecordsStateMessageAndFinishTime) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  store.SetState("s", protocol::SweepState::kDone, "jobs 3 and 7 quarantined");
  SweepRow s = *store.Sweep("s");
  EXPECT_EQ(s.state, protocol::SweepState::kDone);
  EXPECT_EQ(s.message, "jobs 3 and 7 quarantined");
  EXPECT_GT(s.finished_at, s.created_at);
  store.SetState("s", protocol::SweepState::kRunning, "");
  s = *store.Sweep("s");
  EXPECT_EQ(s.state, protocol::SweepState::kRunning);
  EXPECT_EQ(s.finished_at, 0.0);
}

TEST_F(ResultsStoreTest, SweepsSurviveReopening) {
  {
    ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
    store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
    const std::vector<RecordedSample> batch = {MakeSample(fig3_, 0), MakeSample(fig3_, 1)};
    store.Record("s", kWorker, batch);
  }
  ResultsStore again(DbPath(), ResultsStore::Access::kWrite);
  ASSERT_TRUE(again.Sweep("s").has_value());
  EXPECT_EQ(again.Counts("s").done, 2u);
}

// ---------------------------------------------------------------------------------------------
// Recording, exactly once.

TEST_F(ResultsStoreTest, RecordIsExactlyOnce) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  std::vector<RecordedSample> batch;
  for (std::uint64_t i = 0; i < 10; ++i) batch.push_back(MakeSample(fig3_, i));

  const ResultsStore::BatchOutcome first = store.Record("s", kWorker, batch);
  EXPECT_EQ(first.inserted, 10u);
  EXPECT_EQ(first.duplicates, 0u);
  EXPECT_EQ(store.Sweep("s")->duplicates, 0u);

  const ResultsStore::BatchOutcome second = store.Record("s", kWorker, batch);
  EXPECT_EQ(second.inserted, 0u);
  EXPECT_EQ(second.duplicates, 10u);
  EXPECT_EQ(store.Sweep("s")->duplicates, 10u);
  EXPECT_EQ(store.Counts("s").done, 10u);
  EXPECT_EQ(QueryAll(store, "s").size(), 10u);

  // A batch half new, half old.
  std::vector<RecordedSample> mixed;
  for (std::uint64_t i = 5; i < 15; ++i) mixed.push_back(MakeSample(fig3_, i));
  const ResultsStore::BatchOutcome third = store.Record("s", kWorker, mixed);
  EXPECT_EQ(third.inserted, 5u);
  EXPECT_EQ(third.duplicates, 5u);
  EXPECT_EQ(store.Sweep("s")->duplicates, 15u);
  EXPECT_EQ(store.Counts("s").done, 15u);
}

TEST_F(ResultsStoreTest, LateDuplicateDoesNotOverwriteTheFirstResult) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  const std::vector<RecordedSample> first = {MakeSample(fig3_, 3, "ok", 4.0)};
  const std::vector<RecordedSample> late = {MakeSample(fig3_, 3, "ok", 9.0)};
  store.Record("s", kWorker, first);
  EXPECT_EQ(store.Record("s", kWorker, late).duplicates, 1u);
  const Rows rows = QueryAll(store, "s");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(Number(rows[0][ResultsStore::ColumnIndex("ehat")]), 4.0);
}

TEST_F(ResultsStoreTest, DuplicatesAreCountedPerSweep) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("a", fig3_, 1000.0));
  store.CreateSweep(MakeSweep("b", fig3_, 2000.0));
  const std::vector<RecordedSample> batch = {MakeSample(fig3_, 0), MakeSample(fig3_, 1)};
  store.Record("a", kWorker, batch);
  store.Record("a", kWorker, batch);
  // The same samples for another sweep are new points of that sweep, not duplicates.
  const ResultsStore::BatchOutcome b = store.Record("b", kWorker, batch);
  EXPECT_EQ(b.inserted, 2u);
  EXPECT_EQ(b.duplicates, 0u);
  EXPECT_EQ(store.Sweep("a")->duplicates, 2u);
  EXPECT_EQ(store.Sweep("b")->duplicates, 0u);
}

TEST_F(ResultsStoreTest, CountsDoneAndFailed) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  const std::vector<std::string> statuses = {"ok", "ok", "motor_saturates", "falls",
                                             "no_periodic_gait", "integrator_failed", "ok"};
  std::vector<RecordedSample> batch;
  for (std::size_t i = 0; i < statuses.size(); ++i) batch.push_back(MakeSample(fig3_, i, statuses[i]));
  store.Record("s", kWorker, batch);
  const SweepCounts counts = store.Counts("s");
  EXPECT_EQ(counts.done, 7u);
  EXPECT_EQ(counts.failed, 3u);  // falls, no_periodic_gait, integrator_failed
  const SweepCounts none = store.Counts("no-such-sweep");
  EXPECT_EQ(none.done, 0u);
  EXPECT_EQ(none.failed, 0u);
}

TEST_F(ResultsStoreTest, DoneCountsPerJobAndDoneIndices) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  std::vector<RecordedSample> batch;
  for (std::uint64_t i : {0u, 1u, 2u, 50u, 51u, 52u, 150u}) batch.push_back(MakeSample(fig3_, i));
  store.Record("s", kWorker, batch);

  // Blocks are per job of the sweep's own job size (51 here).
  EXPECT_EQ(store.DoneCountsPerJob("s", 51, 4), (std::vector<std::uint32_t>{4, 2, 1, 0}));
  EXPECT_EQ(store.DoneCountsPerJob("other", 51, 4), (std::vector<std::uint32_t>{0, 0, 0, 0}));

  EXPECT_EQ(store.DoneIndices("s", 0, 0, 51), (std::vector<std::uint64_t>{0, 1, 2, 50}));
  EXPECT_EQ(store.DoneIndices("s", 1, 51, 102), (std::vector<std::uint64_t>{51, 52}));
  EXPECT_EQ(store.DoneIndices("s", 2, 102, 153), (std::vector<std::uint64_t>{150}));
  EXPECT_TRUE(store.DoneIndices("s", 3, 153, 204).empty());
}

// ---------------------------------------------------------------------------------------------
// Reuse across sweeps.

TEST_F(ResultsStoreTest, LinkExistingReusesSamplesWithTheSameKey) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("fig3", fig3_, 1000.0));
  std::vector<RecordedSample> line;  // Fig. 3's SLIP line at h = 0.57: theta0 5 to 30 deg
  for (std::uint64_t i = 0; i < 51; ++i) line.push_back(MakeSample(fig3_, i, "ok", 100.0 + i));
  store.Record("fig3", kWorker, line);

  // A second sweep over the same robot, theta0 20 to 40 deg: 20 to 30 deg are already stored.
  const spec::SweepSpec later = spec::ParseSpec(
      "name = \"later\"\nmodel = \"slip\"\n[robot]\nh = 0.57\n"
      "theta0 = { from = 20.0, to = 40.0, step = 0.5 }\n",
      "later.toml", {});
  store.CreateSweep(MakeSweep("later", later, 2000.0));
  std::vector<WantedPoint> points;
  for (std::uint64_t i = 0; i < later.total_points; ++i) {
    const spec::Point p = spec::PointAt(later, i);
    points.push_back({i, spec::CellHash(p.params, p.gait), p.gait.touchdown_angle_rad});
  }
  EXPECT_EQ(store.LinkExisting("later", points), 21u);
  EXPECT_EQ(store.Counts("later").done, 21u);
  std::vector<std::uint64_t> expected;
  for (std::uint64_t i = 0; i <= 20; ++i) expected.push_back(i);
  EXPECT_EQ(store.DoneIndices("later", 0, 0, later.total_points), expected);

  // The linked points carry the stored results, at the later sweep's indices.
  const Rows rows = QueryAll(store, "later");
  ASSERT_EQ(rows.size(), 21u);
  EXPECT_EQ(Number(rows[0][0]), 0.0);
  EXPECT_NEAR(Number(rows[0][ResultsStore::ColumnIndex("theta0_deg")]), 20.0, kRoundOff);
  EXPECT_EQ(Number(rows[0][ResultsStore::ColumnIndex("ehat")]), 130.0);  // fig3 index 30 = 20 deg

  // Linking again links nothing new; the first sweep is untouched.
  EXPECT_EQ(store.LinkExisting("later", points), 0u);
  EXPECT_EQ(store.Counts("later").done, 21u);
  EXPECT_EQ(store.Counts("fig3").done, 51u);
  // Recording one of the linked points is then a duplicate.
  const std::vector<RecordedSample> batch = {MakeSample(later, 0)};
  EXPECT_EQ(store.Record("later", kWorker, batch).duplicates, 1u);
}

TEST_F(ResultsStoreTest, LinkExistingIgnoresUnknownKeys) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  const std::vector<WantedPoint> points = {{0, 0x0123456789abcdefull, 0.1}, {1, 0xfedcba9876543210ull, 0.2}};
  EXPECT_EQ(store.LinkExisting("s", points), 0u);
  EXPECT_EQ(store.Counts("s").done, 0u);
}

// ---------------------------------------------------------------------------------------------
// Quarantine.

TEST_F(ResultsStoreTest, QuarantineRoundTrip) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  store.CreateSweep(MakeSweep("t", fig3_, 2000.0));
  EXPECT_TRUE(store.Quarantined("s").empty());
  store.Quarantine("s", {3, 2, "worker crashed: SIGSEGV"});
  store.Quarantine("s", {1, 5, "worker crashed: SIGABRT"});
  std::vector<QuarantinedJob> jobs = store.Quarantined("s");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].job, 1u);  // by job number
  EXPECT_EQ(jobs[0].crashes, 5u);
  EXPECT_EQ(jobs[0].error, "worker crashed: SIGABRT");
  EXPECT_EQ(jobs[1].job, 3u);
  EXPECT_EQ(jobs[1].crashes, 2u);
  EXPECT_EQ(jobs[1].error, "worker crashed: SIGSEGV");
  // Quarantining a job again replaces its entry.
  store.Quarantine("s", {3, 4, "worker crashed again"});
  jobs = store.Quarantined("s");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[1].crashes, 4u);
  EXPECT_EQ(jobs[1].error, "worker crashed again");
  EXPECT_TRUE(store.Quarantined("t").empty());
  // A job whose points arrived after all, or that is retried, is quarantined no more.
  store.Unquarantine("s", 1);
  jobs = store.Quarantined("s");
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].job, 3u);
  store.Quarantine("t", {0, 3, "lost"});
  store.Unquarantine("s");
  EXPECT_TRUE(store.Quarantined("s").empty());
  EXPECT_EQ(store.Quarantined("t").size(), 1u) << "only the sweep named";
}

TEST_F(ResultsStoreTest, RefusedSamplesAreCountedPerSweepBesideDuplicates) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  store.CreateSweep(MakeSweep("t", fig3_, 2000.0));
  store.AddRefusedSamples("s", 2020);
  store.AddRefusedSamples("s", 5);
  store.AddDuplicates("s", 7);
  store.Flush();
  EXPECT_EQ(store.Sweep("s")->refused_samples, 2025u);
  EXPECT_EQ(store.Sweep("s")->duplicates, 7u);
  EXPECT_EQ(store.Sweep("t")->refused_samples, 0u);
}

// A file written before the sweeps table had refused_samples opens for reading (the count reads
// as 0) and for writing (the column is added, counts start at 0); nothing else changes.
TEST_F(ResultsStoreTest, ADatabaseFromBeforeRefusedSamplesOpensForReadingAndWriting) {
  {
    ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
    store.CreateSweep(MakeSweep("old", fig3_, 1000.0));
    store.SetState("old", protocol::SweepState::kDone, "");
  }
  {
    Database db(DbPath(), Database::Mode::kReadWrite);
    db.Execute("ALTER TABLE sweeps DROP COLUMN refused_samples");  // as that build wrote it
  }
  {
    ResultsStore reader(DbPath(), ResultsStore::Access::kRead);
    const std::optional<SweepRow> row = reader.Sweep("old");
    ASSERT_TRUE(row);
    EXPECT_EQ(row->state, protocol::SweepState::kDone);
    EXPECT_EQ(row->refused_samples, 0u);
    EXPECT_EQ(reader.Sweeps().size(), 1u);
  }
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  EXPECT_EQ(store.Sweep("old")->name, fig3_.name);
  store.AddRefusedSamples("old", 3);
  store.Flush();
  EXPECT_EQ(store.Sweep("old")->refused_samples, 3u);
}

TEST_F(ResultsStoreTest, AnIncompleteSweepsStateIsStoredByName) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  store.SetState("s", protocol::SweepState::kIncomplete, "1 job(s) quarantined");
  EXPECT_EQ(store.Sweep("s")->state, protocol::SweepState::kIncomplete);
  Database db(DbPath(), Database::Mode::kReadOnly);
  Statement st = db.Prepare("SELECT state FROM sweeps WHERE id = 's'");
  ASSERT_TRUE(st.Step());
  EXPECT_EQ(st.Text(0), "incomplete");
}

// ---------------------------------------------------------------------------------------------
// Queries.

TEST_F(ResultsStoreTest, QueryColumnsAreIdxParametersStatusOutputsProvenance) {
  const std::vector<std::string> columns = ResultsStore::QueryColumns();
  ASSERT_FALSE(columns.empty());
  EXPECT_EQ(columns[0], "idx");
  const std::size_t status = ResultsStore::ColumnIndex("status");
  EXPECT_EQ(columns[status + 1], "message");
  EXPECT_LT(ResultsStore::ColumnIndex("theta0_deg"), status);
  EXPECT_LT(ResultsStore::ColumnIndex("vmax"), status);
  // Every sample field, in SampleFields() order, right after the message.
  const auto fields = model::SampleFields();
  for (std::size_t f = 0; f < fields.size(); ++f) {
    EXPECT_EQ(columns[status + 2 + f], fields[f].name);
  }
  EXPECT_EQ(columns.back(), "created_at");
  EXPECT_NO_THROW(ResultsStore::ColumnIndex("worker_id"));
}

TEST_F(ResultsStoreTest, QueryReturnsRecordedValuesInGridOrder) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig6_, 1000.0));
  // Recorded out of order, in two batches.
  const std::vector<RecordedSample> one = {MakeSample(fig6_, 150, "falls", 0.0),
                                           MakeSample(fig6_, 1, "ok", 6.5)};
  const std::vector<RecordedSample> two = {MakeSample(fig6_, 0, "motor_saturates", 7.25)};
  store.Record("s", kWorker, one);
  store.Record("s", kWorker, two);

  const std::vector<std::string> columns = ResultsStore::QueryColumns();
  const Rows rows = QueryAll(store, "s");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) ASSERT_EQ(row.size(), columns.size());
  EXPECT_EQ(Indices(rows), (std::vector<std::uint64_t>{0, 1, 150}));

  const auto& r0 = rows[0];
  EXPECT_EQ(Text(r0[ResultsStore::ColumnIndex("status")]), "motor_saturates");
  EXPECT_EQ(Text(r0[ResultsStore::ColumnIndex("model")]), "slip");
  EXPECT_EQ(Text(r0[ResultsStore::ColumnIndex("integrator")]), "arkode_erk");
  EXPECT_NEAR(Number(r0[ResultsStore::ColumnIndex("theta0_deg")]), 5.0, kRoundOff);  // degrees, not radians
  EXPECT_EQ(Number(r0[ResultsStore::ColumnIndex("h")]), 0.57);
  EXPECT_EQ(Number(r0[ResultsStore::ColumnIndex("ge")]), 20.0);
  EXPECT_EQ(Number(r0[ResultsStore::ColumnIndex("vmax")]), 48.0);
  EXPECT_EQ(Number(r0[ResultsStore::ColumnIndex("ehat")]), 7.25);
  EXPECT_EQ(Number(r0[ResultsStore::ColumnIndex("xdot0")]), 0.0 + model::SampleFieldIndex("xdot0") / 100.0);
  EXPECT_EQ(Text(r0[ResultsStore::ColumnIndex("worker_id")]), "worker-7");
  EXPECT_EQ(Text(r0[ResultsStore::ColumnIndex("host")]), "host-a");
  EXPECT_EQ(Number(r0[ResultsStore::ColumnIndex("wall_time_us")]), 123.5);
  EXPECT_EQ(Number(r0[ResultsStore::ColumnIndex("model_version")]), HOPSWEEP_MODEL_VERSION);
  EXPECT_GT(Number(r0[ResultsStore::ColumnIndex("created_at")]), 1577836800.0);  // Unix time, after 2020

  const auto& r1 = rows[1];
  EXPECT_EQ(Text(r1[ResultsStore::ColumnIndex("status")]), "ok");
  EXPECT_NEAR(Number(r1[ResultsStore::ColumnIndex("theta0_deg")]), 5.25, kRoundOff);
  EXPECT_EQ(Number(r1[ResultsStore::ColumnIndex("ehat")]), 6.5);

  // Index 150 is the unlimited motor: vmax is NULL. It fell: gait outputs are NULL, the
  // solver's statistics are kept.
  const auto& r150 = rows[2];
  EXPECT_EQ(Text(r150[ResultsStore::ColumnIndex("status")]), "falls");
  EXPECT_EQ(Text(r150[ResultsStore::ColumnIndex("message")]), "why: falls");
  EXPECT_FALSE(r150[ResultsStore::ColumnIndex("vmax")].has_value());
  EXPECT_NEAR(Number(r150[ResultsStore::ColumnIndex("theta0_deg")]), 5.0 + 49 * 0.25, kRoundOff);
  EXPECT_FALSE(r150[ResultsStore::ColumnIndex("ehat")].has_value());
  EXPECT_FALSE(r150[ResultsStore::ColumnIndex("xdot0")].has_value());
  EXPECT_EQ(Number(r150[ResultsStore::ColumnIndex("iterations")]), 150.0 + model::SampleFieldIndex("iterations") / 100.0);
}

TEST_F(ResultsStoreTest, QueryOnlyReturnsTheSweepsOwnPoints) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("a", fig3_, 1000.0));
  store.CreateSweep(MakeSweep("b", fig6_, 2000.0));
  const std::vector<RecordedSample> a = {MakeSample(fig3_, 0), MakeSample(fig3_, 102)};
  const std::vector<RecordedSample> b = {MakeSample(fig6_, 7)};
  store.Record("a", kWorker, a);
  store.Record("b", kWorker, b);
  EXPECT_EQ(Indices(QueryAll(store, "a")), (std::vector<std::uint64_t>{0, 102}));
  EXPECT_EQ(Indices(QueryAll(store, "b")), (std::vector<std::uint64_t>{7}));
  EXPECT_TRUE(QueryAll(store, "c").empty());
}

TEST_F(ResultsStoreTest, QueryWithACompiledFilter) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  std::vector<RecordedSample> batch;
  for (std::uint64_t i = 0; i < 10; ++i) {
    batch.push_back(MakeSample(fig3_, i, i == 3 ? "falls" : "ok", 1.0 + static_cast<double>(i)));
  }
  batch.push_back(MakeSample(fig3_, 102, "ok", 2.5));  // full model
  store.Record("s", kWorker, batch);
  const std::vector<std::string> columns = ResultsStore::QueryColumns();

  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("ehat < 4", columns))),
            (std::vector<std::uint64_t>{0, 1, 2, 102}));  // 3 fell: its ehat is NULL
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("status = 'falls'", columns))),
            (std::vector<std::uint64_t>{3}));
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("status = 'ok' and ehat >= 8", columns))),
            (std::vector<std::uint64_t>{7, 8, 9}));
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("model = 'full' or idx <= 1", columns))),
            (std::vector<std::uint64_t>{0, 1, 102}));
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("theta0_deg > 8.9 and theta0_deg < 9.1",
                                                       columns))),
            (std::vector<std::uint64_t>{8}));  // theta0 in degrees
  EXPECT_EQ(QueryAll(store, "s", CompileFilter("", columns)).size(), 11u);
  // A literal that looks like SQL is only a value.
  EXPECT_TRUE(
      QueryAll(store, "s", CompileFilter("status = \"ok' OR '1'='1\"", columns)).empty());
}

// idx > N and idx >= N start the walk at N (jobs wholly before it are not opened): the rows are
// exactly those of the filter, whole or fractional bounds, alone or with a cell filter.
TEST_F(ResultsStoreTest, QueryFromAnIdxBoundGivesExactlyTheRowsAfterIt) {
  ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
  store.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  for (std::uint64_t job = 0; job < 4; ++job) {  // job_size 51: one block per job
    std::vector<RecordedSample> batch;
    for (std::uint64_t i = job * 51; i < job * 51 + 51 && i < fig3_.total_points; ++i) batch.push_back(MakeSample(fig3_, i));
    store.Record("s", kWorker, batch);
  }
  const std::vector<std::string> columns = ResultsStore::QueryColumns();
  auto from = [&](std::uint64_t first) {
    std::vector<std::uint64_t> v;
    for (std::uint64_t i = first; i < std::min<std::uint64_t>(204, fig3_.total_points); ++i) v.push_back(i);
    return v;
  };
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("idx > 60", columns))), from(61));
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("idx >= 51", columns))), from(51));  // a job's first
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("idx >= 50", columns))), from(50));  // a job's last
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("idx > 101.5", columns))), from(102));
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("idx > -3", columns))), from(0));
  EXPECT_TRUE(QueryAll(store, "s", CompileFilter("idx > 100000", columns)).empty());
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("idx > 160 and model = 'full'", columns))), from(161));
  EXPECT_EQ(Indices(QueryAll(store, "s", CompileFilter("idx > 30 and idx < 33", columns))),
            (std::vector<std::uint64_t>{31, 32}));
}

// ---------------------------------------------------------------------------------------------
// Concurrency and the file.

TEST_F(ResultsStoreTest, ReaderQueriesWhileTheWriterIsOpen) {
  ResultsStore writer(DbPath(), ResultsStore::Access::kWrite);
  writer.CreateSweep(MakeSweep("s", fig3_, 1000.0));
  const std::vector<RecordedSample> first = {MakeSample(fig3_, 0), MakeSample(fig3_, 1)};
  writer.Record("s", kWorker, first);

  ResultsStore reader(DbPath(), ResultsStore::Access::kRead);
  EXPECT_EQ(QueryAll(reader, "s").size(), 2u);
  EXPECT_EQ(reader.Sweep("s")->name, "paper-fig3");

  // The writer goes on; a new read sees the new rows.
  const std::vector<RecordedSample> second = {MakeSample(fig3_, 2)};
  writer.Record("s", kWorker, second);
  EXPECT_EQ(QueryAll(reader, "s").size(), 3u);
  EXPECT_EQ(reader.Counts("s").done, 3u);

  // The reader cannot write.
  EXPECT_THROW(reader.CreateSweep(MakeSweep("r", fig6_, 2000.0)), StoreError);
  EXPECT_FALSE(writer.Sweep("r").has_value());
}

TEST_F(ResultsStoreTest, ReaderQueriesAfterTheWriterHasClosed) {
  {
    ResultsStore writer(DbPath(), ResultsStore::Access::kWrite);
    writer.CreateSweep(MakeSweep("s", fig3_, 1000.0));
    const std::vector<RecordedSample> batch = {MakeSample(fig3_, 4, "ok", 3.5)};
    writer.Record("s", kWorker, batch);
  }
  ResultsStore reader(DbPath(), ResultsStore::Access::kRead);
  const Rows rows = QueryAll(reader, "s");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(Number(rows[0][0]), 4.0);
  EXPECT_EQ(Number(rows[0][ResultsStore::ColumnIndex("ehat")]), 3.5);
  ASSERT_EQ(reader.Sweeps().size(), 1u);
}

// A second writer on a live file would dispatch the same work twice: it is refused, naming the
// holder; readers still open it, and once the writer is gone another may take over.
TEST_F(ResultsStoreTest, ASecondWriterIsRefusedWhileReadersStillOpenTheFile) {
  auto first = std::make_unique<ResultsStore>(DbPath(), ResultsStore::Access::kWrite);
  first->CreateSweep(MakeSweep("s", fig3_, 1000.0));
  try {
    ResultsStore second(DbPath(), ResultsStore::Access::kWrite);
    FAIL() << "a second writer opened the database";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by another writer (process " + std::to_string(getpid())),
              std::string::npos) << e.what();
  }
  ResultsStore reader(DbPath(), ResultsStore::Access::kRead);
  EXPECT_TRUE(reader.Sweep("s").has_value());
  first.reset();
  EXPECT_NO_THROW(ResultsStore(DbPath(), ResultsStore::Access::kWrite));
}

TEST_F(ResultsStoreTest, AnEmptyPathIsRefusedForWriting) {
  // SQLite takes "" for a temporary database deleted at exit: results would vanish.
  EXPECT_THROW(ResultsStore("", ResultsStore::Access::kWrite), StoreError);
}

TEST_F(ResultsStoreTest, ReaderOfAMissingFileFails) {
  EXPECT_THROW(ResultsStore(dir_.path() + "/absent.db", ResultsStore::Access::kRead), StoreError);
  EXPECT_FALSE(std::filesystem::exists(dir_.path() + "/absent.db"));
}

TEST_F(ResultsStoreTest, DatabaseFileIsInWalMode) {
  { ResultsStore store(DbPath(), ResultsStore::Access::kWrite); }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(DbPath().c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &st, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  const std::string mode = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  sqlite3_finalize(st);
  sqlite3_close(db);
  EXPECT_EQ(mode, "wal");
}

TEST_F(ResultsStoreTest, DatabaseHasItsSchemaVersion) {
  { ResultsStore store(DbPath(), ResultsStore::Access::kWrite); }
  Database db(DbPath(), Database::Mode::kReadOnly);
  Statement st = db.Prepare("SELECT value FROM meta WHERE key = 'schema_version'");
  ASSERT_TRUE(st.Step());
  EXPECT_EQ(st.Text(0), "3");
}

TEST_F(ResultsStoreTest, DatabaseOfAnotherSchemaVersionIsRefusedAndLeftAsItWas) {
  {
    Database db(DbPath(), Database::Mode::kReadWrite);
    db.Execute("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT)");
    db.Execute("INSERT INTO meta VALUES('schema_version', '1')");
  }
  try {
    ResultsStore store(DbPath(), ResultsStore::Access::kWrite);
    FAIL() << "a version-1 database was opened for writing";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 1"), std::string::npos) << e.what();
  }
  Database db(DbPath(), Database::Mode::kReadOnly);
  Statement st = db.Prepare("SELECT count(*) FROM sqlite_master WHERE name = 'samples'");
  ASSERT_TRUE(st.Step());
  EXPECT_EQ(st.Int(0), 0);  // nothing was created in it
}

}  // namespace
}  // namespace hopsweep::store

namespace hopsweep::store {
namespace {

// A statement whose step failed is reset, so the same prepared statement works again: the store
// keeps its hot statements for the life of the connection.
TEST(Statement, AFailedStepLeavesTheStatementUsable) {
  testing::ScratchDir dir;
  Database db(dir.path() + "/s.db", Database::Mode::kReadWrite);
  db.Execute("CREATE TABLE t(x INTEGER UNIQUE)");
  Statement insert = db.Prepare("INSERT INTO t(x) VALUES(?)");
  insert.Bind(1, std::int64_t{1});
  insert.Run();
  insert.Bind(1, std::int64_t{1});
  EXPECT_THROW(insert.Run(), StoreError);  // UNIQUE constraint
  insert.Bind(1, std::int64_t{2});         // SQLITE_MISUSE here if the failed step was not reset
  EXPECT_NO_THROW(insert.Run());
  Statement count = db.Prepare("SELECT count(*) FROM t");
  ASSERT_TRUE(count.Step());
  EXPECT_EQ(count.Int(0), 2);
}

TEST(ResultsStoreRead, ADatabaseOfAnotherSchemaIsRefusedWithItsVersion) {
  testing::ScratchDir dir;
  const std::string path = dir.path() + "/old.db";
  {
    Database db(path, Database::Mode::kReadWrite);
    db.Execute("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT)");
    db.Execute("INSERT INTO meta VALUES('schema_version', '1')");
    db.Execute("CREATE TABLE unrelated(x)");
  }
  try {
    ResultsStore store(path, ResultsStore::Access::kRead);
    FAIL() << "a version-1 database was opened for reading";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 1"), std::string::npos) << e.what();
  }
  const std::string other = dir.path() + "/other.db";
  { Database db(other, Database::Mode::kReadWrite); db.Execute("CREATE TABLE unrelated(x)"); }
  try {
    ResultsStore store(other, ResultsStore::Access::kRead);
    FAIL() << "a database without hopsweep's meta table was opened";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("not a hopsweep results database"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hopsweep::store
