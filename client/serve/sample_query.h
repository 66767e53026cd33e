#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/serve/http_types.h"
#include "client/serve/request_params.h"
#include "core/store/results_store.h"

// A sweep's stored samples through the --where filter of `hopsweep query` (same grammar, same
// columns): one page of rows as JSON, or every matching row as CSV written piece by piece to
// the client. Neither holds more than a page (or one CSV buffer) in memory, and the reading
// stops as soon as the page is full or the client has gone.

namespace hopsweep::serve {

struct SamplePage {
  std::vector<std::string> columns;
  nlohmann::json rows = nlohmann::json::array();  // arrays, one cell per column
  bool more = false;                              // rows beyond this page match too
  std::optional<std::uint64_t> next_after;        // with more: after= for the next page
};

// The filter compiled against the query columns; a bad one is ApiError(400) with the
// compiler's message (the position and what was expected).
store::SqlFilter CompileWhere(const std::string& where);

SamplePage QuerySamples(store::ResultsStore& store, const std::string& sweep_id, const std::string& where,
                        const PageRequest& page);

// The CSV of `hopsweep query ID --where W --format csv`, at most max_rows rows. Returns the rows written.
std::uint64_t StreamSamplesCsv(store::ResultsStore& store, const std::string& sweep_id,
                               const store::SqlFilter& filter, std::uint64_t max_rows, const ChunkWriter& write);

}  // namespace hopsweep::serve
