#pragma once

#include <optional>
#include <string>
#include <string_view>

// The dashboard's URL space as data: MatchRoute turns a method and a (percent-decoded) path
// into a Route, or says why it is none. Path segments that name things (sweep ids, plot and
// asset names) must be made of [A-Za-z0-9._-] and may not be "." or "..", so no route ever
// reaches outside what the server itself holds (assets are embedded; there is no file route).

namespace hopsweep::serve {

enum class RouteKind {
  kSweepsPage,    // GET /
  kSweepPage,     // GET /sweeps/ID
  kQueryPage,     // GET /sweeps/ID/query
  kDesignPage,    // GET /designs/ID
  kAsset,         // GET /assets/NAME
  kServerInfo,    // GET /api/server
  kSweeps,        // GET /api/sweeps
  kSubmit,        // POST /api/sweeps          (--allow-control)
  kEventsAll,     // GET /api/events           (SSE, every sweep)
  kSweep,         // GET /api/sweeps/ID
  kCancel,        // POST /api/sweeps/ID/cancel (--allow-control)
  kOptima,        // GET /api/sweeps/ID/optima
  kErrors,        // GET /api/sweeps/ID/errors
  kFits,          // GET /api/sweeps/ID/fits
  kSamples,       // GET /api/sweeps/ID/samples
  kSamplesCsv,    // GET /api/sweeps/ID/samples.csv
  kEvents,        // GET /api/sweeps/ID/events  (SSE)
  kWorkers,       // GET /api/sweeps/ID/workers
  kPlots,         // GET /api/sweeps/ID/plots
  kPlot,          // GET /api/sweeps/ID/plots/NAME.svg
  kCells,         // GET /api/sweeps/ID/cells   (the interactive plots' cells)
  kCurves,        // GET /api/sweeps/ID/curves  (their e_hat curves, thinned)
  kDesigns,       // GET /api/designs
  kDesign,        // GET /api/designs/ID
  kDesignPlot,    // GET /api/designs/ID/plots/NAME.svg
};

struct Route {
  RouteKind kind;
  std::string sweep_id;  // for routes under a sweep, and a design's id for routes of a design
  std::string name;      // asset or plot name (without .svg)
};

enum class RouteError { kNotFound, kMethodNotAllowed };

struct RouteMatch {
  std::optional<Route> route;
  RouteError error = RouteError::kNotFound;  // when there is no route
  std::string allowed;                        // kMethodNotAllowed: the method the path takes
};

RouteMatch MatchRoute(std::string_view method, std::string_view path);

// A name segment as MatchRoute accepts it: 1-128 of [A-Za-z0-9._-], not "." or "..".
bool IsSafeName(std::string_view segment);

}  // namespace hopsweep::serve
