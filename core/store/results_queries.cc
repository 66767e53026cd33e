#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "core/model/optimum.h"
#include "core/model/sample_fields.h"
#include "core/model/units.h"
#include "core/store/point_reader.h"
#include "core/store/results_store.h"
#include "core/store/schema.h"

// The read side of the results database: a sweep's points as query rows (what `hopsweep query`
// prints, through the sample_rows table and its --where filter) or as typed cells and samples
// read straight from the blocks (what analysis reads), and the outcomes of adaptive searches.

namespace hopsweep::store {
namespace {

void BindFilter(Statement& st, const std::string& sweep_id, const SqlFilter& filter) {
  st.Bind(1, sweep_id);
  int i = 2;
  for (const auto& v : filter.values) {
    if (const double* d = std::get_if<double>(&v)) st.Bind(i++, *d);
    else st.Bind(i++, std::get<std::string>(v));
  }
}

std::string Where(const SqlFilter& filter) {
  return " FROM sample_rows WHERE sweep_id = ?" + (filter.sql.empty() ? std::string() : " AND (" + filter.sql + ")");
}

}  // namespace

std::vector<std::string> ResultsStore::QueryColumns() { return schema::QueryColumns(); }

std::size_t ResultsStore::ColumnIndex(const std::string& name) {
  const std::vector<std::string> columns = QueryColumns();
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("no query column " + name);
  return static_cast<std::size_t>(it - columns.begin());
}

void ResultsStore::Query(const std::string& sweep_id, const SqlFilter& filter,
                         const std::function<void(const std::vector<Cell>&)>& row) {
  std::string columns;
  for (const std::string& c : QueryColumns()) columns += (columns.empty() ? "" : ",") + c;
  Statement st = db_.Prepare("SELECT " + columns + Where(filter) + " ORDER BY idx");
  BindFilter(st, sweep_id, filter);
  std::vector<Cell> cells;
  while (st.Step()) {
    cells.clear();
    for (int c = 0; c < st.ColumnCount(); ++c) {
      if (st.IsNull(c)) cells.emplace_back(std::nullopt);
      else if (st.IsText(c)) cells.emplace_back(st.Text(c));
      else cells.emplace_back(st.Double(c));
    }
    row(cells);
  }
}

std::vector<std::int64_t> ResultsStore::CellsMatching(const std::string& sweep_id, const SqlFilter& filter) {
  Statement st = db_.Prepare("SELECT DISTINCT cell_id" + Where(filter));
  BindFilter(st, sweep_id, filter);
  std::vector<std::int64_t> cells;
  while (st.Step()) cells.push_back(st.Int(0));
  return cells;
}

void ResultsStore::ForEachSample(const std::string& sweep_id, const SampleVisitor& visit,
                                 const std::optional<std::vector<std::int64_t>>& cells, bool evaluations) {
  std::optional<std::unordered_set<std::int64_t>> only;
  if (cells) only.emplace(cells->begin(), cells->end());
  BlockCache cache(db_);
  PointReader reader(db_, cache, sweep_id, std::move(only), 0, evaluations);
  const std::span<const model::SampleField> fields = model::SampleFields();
  StoredCell cell;
  StoredSample sample;
  sample.values.resize(fields.size());
  PointRef p;
  while (reader.Next(p)) {
    if (cell.id != p.cell->id) cell = *p.cell;
    const protocol::SampleColumns& s = p.block->samples;
    sample.idx = p.idx;
    sample.theta0_deg = model::RadToDeg(s.theta0_rad[p.row]);
    sample.status = s.statuses[p.row];
    sample.role = s.roles[p.row];
    const std::span<const double> row = s.row_values(p.row);
    for (std::size_t f = 0; f < fields.size(); ++f) {
      sample.values[f] = model::FieldKnown(f, sample.status, row) ? row[f] : std::numeric_limits<double>::quiet_NaN();
    }
    cell.gait.touchdown_angle_rad = s.theta0_rad[p.row];
    visit(cell, sample);
  }
}

std::map<std::uint64_t, SearchRow> ResultsStore::Searches(const std::string& sweep_id) {
  Statement st = db_.Prepare(
      "SELECT idx, status, theta0_opt_deg, theta0_unconstrained_deg, theta0_crit_deg, motor_constraint_active, "
      "on_scan_edge, samples, evaluations FROM searches WHERE sweep_id = ? ORDER BY idx");
  st.Bind(1, sweep_id);
  std::map<std::uint64_t, SearchRow> rows;
  while (st.Step()) {
    SearchRow r;
    r.idx = static_cast<std::uint64_t>(st.Int(0));
    protocol::SearchOutcome& o = r.outcome;
    o.status = model::ParseOptimumStatus(st.Text(1)).value_or(model::OptimumStatus::kNoGait);
    o.theta0_opt_rad = model::DegToRad(st.Double(2));
    o.theta0_unconstrained_rad = model::DegToRad(st.Double(3));
    if (!st.IsNull(4)) o.theta0_crit_rad = model::DegToRad(st.Double(4));
    o.motor_constraint_active = st.Int(5) != 0;
    o.on_scan_edge = st.Int(6) != 0;
    o.samples = static_cast<std::uint32_t>(st.Int(7));
    r.stored_evaluations = static_cast<std::uint32_t>(st.Int(8));
    rows[r.idx] = r;
  }
  return rows;
}

}  // namespace hopsweep::store
