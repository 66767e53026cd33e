#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/protocol/states.h"
#include "client/serve/plot_panels.h"
#include "core/store/results_store.h"

// What the dashboard shows of a stored sweep beyond its counts: the per-cell optimum table,
// the Table-1-style errors, the fits and the report's figures, computed together from one read
// of the sweep and then kept (views_cache.h). The one file that calls client/analysis,
// client/plot and the printing commands: when those APIs change, sweep_views.cc changes and
// nothing else.

namespace hopsweep::serve {

// A table as JSON cells: numbers, strings or null.
struct TableView {
  std::vector<std::string> columns;
  nlohmann::json rows = nlohmann::json::array();  // arrays, one cell per column
};

struct TitledTable {
  std::string title;
  TableView table;
};

struct FitView {
  std::string name;                // global | powerlaw | surface
  TableView coefficients;          // coefficient, value, stderr
  nlohmann::ordered_json summary;  // observations, residuals, dropped terms, (surface) lambda, ...
  std::string note;                // when not fitted: why
};

struct PlotView {
  std::string name, kind, caption;
  std::string svg;   // empty when not drawn
  std::string note;  // why not drawn
};

struct SweepViews {
  std::string sweep_id;
  protocol::SweepState state = protocol::SweepState::kRunning;  // of the sweep when computed
  std::uint64_t done = 0;            // stored points the views were computed from
  double computed_at_s = 0;          // unix time
  double compute_s = 0;              // how long the computation took
  TableView optima;
  TableView errors;                  // per cell
  std::vector<TitledTable> error_summaries;
  std::vector<FitView> fits;
  std::vector<PlotView> plots;
  std::vector<std::string> notes;    // what is not shown and why
  TableView cells;                   // the interactive plots' cells (explore_views.h)
  std::vector<std::string> varying;  // the cell columns that vary over them

  std::size_t Bytes() const;         // roughly, for the cache's bound
};

struct ViewInputs {
  std::string db_path;
  std::string sweep_id;
  PanelLimits panels;
  // The correction surface (~9 s and ~0.3 GB at 10^4 cells) is fitted only once a sweep has
  // ended, not at every recompute of a running one.
  bool fit_surface = true;
};

// Throws store::StoreError for an unreadable database; every analysis failure is a note.
SweepViews BuildSweepViews(store::ResultsStore& store, const ViewInputs& inputs);

}  // namespace hopsweep::serve
