#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "client/serve/serve_context.h"
#include "client/serve/sweep_views.h"

// JSON forms of what the API returns, shared by the handlers and the pages' initial data.

namespace hopsweep::serve {

// SweepToJson (as `hopsweep list --format json`) with the board's counts (the coordinator's
// when it reports live, else the database's; null until first counted) and the live fields:
// samples_per_s, eta_s, workers_alive, progress_source (live | database | counting).
nlohmann::ordered_json SweepSummaryJson(ServeContext& context, const store::SweepRow& row);

// {status: pending|computing|ready, recomputing, error, done, state, computed_at, compute_s}
nlohmann::ordered_json ViewsStatusJson(ServeContext& context, const std::string& sweep_id,
                                       const std::shared_ptr<const SweepViews>& views);

nlohmann::ordered_json TableJson(const TableView& table);
nlohmann::ordered_json TitledTableJson(const TitledTable& table);
nlohmann::ordered_json FitJson(const FitView& fit);
nlohmann::ordered_json PlotJson(const std::string& sweep_id, const PlotView& plot);
nlohmann::ordered_json ServerInfoJson(ServeContext& context);

// The spec's top-level `description` (user text), or "" when it has none or does not parse.
std::string SpecDescription(const std::string& spec_text);

}  // namespace hopsweep::serve
