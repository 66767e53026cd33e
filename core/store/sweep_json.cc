#include "core/store/sweep_json.h"

namespace hopsweep::store {

protocol::SweepSummary SummaryOf(const SweepRow& row, const SweepCounts& counts) {
  return {.id = row.id, .name = row.name, .state = row.state, .total = row.total, .done = counts.done,
          .failed = counts.failed, .duplicates = row.duplicates, .refused_samples = row.refused_samples,
          .created_at = row.created_at, .finished_at = row.finished_at, .message = row.message, .owner = row.owner};
}

nlohmann::ordered_json SweepToJson(const SweepRow& s, const SweepCounts& counts) { return protocol::Json(SummaryOf(s, counts)); }

nlohmann::ordered_json CellToJson(const ResultsStore::Cell& cell) {
  if (!cell) return nullptr;
  if (const double* d = std::get_if<double>(&*cell)) return *d;
  return std::get<std::string>(*cell);
}

}  // namespace hopsweep::store
