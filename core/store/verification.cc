#include <chrono>

#include "core/store/point_reader.h"
#include "core/store/results_store.h"

// What [verify] and `hopsweep invalidate` need of the store: a job's blocks with who computed
// them, removing a job whose copies disagreed, the outcome rows, and workers no sweep reuses.

namespace hopsweep::store {
namespace {

double WallNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

const char* OutcomeName(VerifyOutcome outcome) { return outcome == VerifyOutcome::kMatch ? "match" : "mismatch"; }

}  // namespace

std::vector<JobBlock> ResultsStore::JobBlocks(const std::string& sweep_id, std::uint64_t job) {
  BlockCache cache(db_);
  Statement st = db_.Prepare(
      "SELECT b.id, coalesce(p.worker_id, '') FROM blocks b LEFT JOIN provenance p ON p.id = b.provenance "
      "WHERE b.sweep_id = ? AND b.job = ? ORDER BY b.id");
  st.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(job));
  std::vector<JobBlock> out;
  while (st.Step()) out.push_back({st.Int(0), st.Text(1), cache.Block(st.Int(0))->samples});
  return out;
}

std::uint64_t ResultsStore::DiscardJob(const std::string& sweep_id, std::uint64_t job, std::uint64_t begin,
                                       std::uint64_t end) {
  WriteScope scope(*this);
  Statement points = db_.Prepare("SELECT coalesce(sum(points), 0) FROM blocks WHERE sweep_id = ? AND job = ?");
  points.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(job));
  points.Step();
  const auto removed = static_cast<std::uint64_t>(points.Int(0));
  const char* of_job = "(SELECT id FROM blocks WHERE sweep_id = ?1 AND job = ?2)";
  for (const std::string& sql : {"DELETE FROM links WHERE block IN " + std::string(of_job),
                                 "DELETE FROM block_cells WHERE block IN " + std::string(of_job),
                                 std::string("DELETE FROM blocks WHERE sweep_id = ?1 AND job = ?2")}) {
    Statement st = db_.Prepare(sql);
    st.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(job));
    st.Run();
  }
  Statement searches = db_.Prepare("DELETE FROM searches WHERE sweep_id = ? AND idx >= ? AND idx < ?");
  searches.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(begin)).Bind(3, static_cast<std::int64_t>(end));
  searches.Run();
  scope.Done();
  Flush();  // the points are missing for every reader at once
  return removed;
}

void ResultsStore::RecordVerification(const VerificationRow& row) {
  Statement st = db_.Prepare("INSERT OR REPLACE INTO verifications VALUES(?,?,?,?,?,?,?)");
  st.Bind(1, row.sweep_id).Bind(2, static_cast<std::int64_t>(row.job)).BindStatic(3, OutcomeName(row.outcome))
      .Bind(4, row.stored_by).Bind(5, row.checked_by).Bind(6, static_cast<std::int64_t>(row.differing))
      .Bind(7, WallNow());
  st.Run();
  Flush();
}

std::vector<VerificationRow> ResultsStore::Verifications(const std::string& sweep_id) {
  Statement st = db_.Prepare(
      "SELECT job, outcome, stored_by, checked_by, differing FROM verifications WHERE sweep_id = ? ORDER BY job");
  st.Bind(1, sweep_id);
  std::vector<VerificationRow> out;
  while (st.Step()) {
    out.push_back({sweep_id, static_cast<std::uint64_t>(st.Int(0)),
                   st.Text(1) == "match" ? VerifyOutcome::kMatch : VerifyOutcome::kMismatch, st.Text(2), st.Text(3),
                   static_cast<std::uint64_t>(st.Int(4))});
  }
  return out;
}

ResultsStore::DistrustOutcome ResultsStore::DistrustWorker(const std::string& worker_id, const std::string& reason) {
  DistrustOutcome out;
  Statement points = db_.Prepare(
      "SELECT coalesce(sum(b.points), 0) FROM blocks b JOIN provenance p ON p.id = b.provenance WHERE p.worker_id = ?");
  points.Bind(1, worker_id);
  points.Step();
  out.points = static_cast<std::uint64_t>(points.Int(0));
  Statement insert = db_.Prepare("INSERT OR IGNORE INTO distrusted VALUES(?,?,?)");
  insert.Bind(1, worker_id).Bind(2, reason).Bind(3, WallNow());
  insert.Run();
  out.already = db_.Changes() == 0;
  Flush();
  return out;
}

}  // namespace hopsweep::store
