#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "client/design/stored_design.h"
#include "core/store/results_store.h"

// The dashboard's views of stored designs (docs/dashboard.md, docs/design.md): the list, one
// design as the object `hopsweep design ID --db FILE --json` prints (design::DesignRunToJson,
// the one codec), and the design page's body. Each design's search is replayed from its stored
// evaluations (client/design/stored_design.h), as the command and the report replay it.

namespace hopsweep::serve {

// Every stored design: id, name, objective, finished, evaluations, ehat (the best design's,
// null when none is feasible). A design whose evaluations are not all stored yet (it is running,
// or was interrupted) is listed with finished false and null evaluations and ehat.
nlohmann::ordered_json DesignListJson(store::ResultsStore& store);

// The stored design `id`; nullopt when the store has none. Throws ApiError 409 when it is not
// finished (an evaluation its search needs is not stored).
std::optional<design::StoredDesign> FindDesign(store::ResultsStore& store, const std::string& id);

// The design page's <main>: the best design's table (or that none is feasible), the evaluations,
// and the figures pareto, pareto_stability and convergence, each an <img> of its SVG URL
// (/api/designs/ID/plots/NAME.svg). Not inline: PLplot's SVG styles every path with a style
// attribute, which the page's CSP (style-src 'self') refuses, and its glyph ids repeat from one
// figure to the next, so three inline figures would share (and misdraw) one another's text.
std::string DesignPageHtml(const design::StoredDesign& design);

// The figure NAME (pareto | pareto_stability | convergence) drawn in memory as SVG. Throws
// ApiError 404 for another name, or when it cannot be drawn (no evaluated design is feasible).
std::string DesignFigureSvg(const design::StoredDesign& design, const std::string& name);

}  // namespace hopsweep::serve
