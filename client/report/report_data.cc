#include "client/report/report_data.h"

#include "core/model/user_error.h"

namespace hopsweep::client::report {

ReportData LoadReportData(store::ResultsStore& store, const std::string& db, const std::string& sweep_id) {
  ReportData data;
  const std::optional<store::SweepRow> sweep = store.Sweep(sweep_id);
  if (!sweep) throw UserError("unknown sweep id " + sweep_id + " (not in " + db + ")");
  data.sweep = *sweep;
  data.counts = store.Counts(sweep_id);
  data.optima = analysis::CellOptima(store, sweep_id);
  if (!data.optima.empty()) data.cells = plot::Join(data.optima, plot::ReadSamples(store, sweep_id));
  return data;
}

}  // namespace hopsweep::client::report
