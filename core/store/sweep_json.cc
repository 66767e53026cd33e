#include "core/store/sweep_json.h"

namespace hopsweep::store {

nlohmann::ordered_json SweepToJson(const SweepRow& s, const SweepCounts& counts) {
  return {{"id", s.id},           {"name", s.name},         {"state", std::string(protocol::Name(s.state))},
          {"total", s.total},     {"done", counts.done},    {"failed", counts.failed},
          {"duplicates", s.duplicates}, {"refused_samples", s.refused_samples},
          {"recomputed_samples", s.duplicates + s.refused_samples}, {"created_at", s.created_at},
          {"finished_at", s.finished_at}, {"message", s.message}, {"owner", s.owner}};
}

nlohmann::ordered_json CellToJson(const ResultsStore::Cell& cell) {
  if (!cell) return nullptr;
  if (const double* d = std::get_if<double>(&*cell)) return *d;
  return std::get<std::string>(*cell);
}

}  // namespace hopsweep::store
