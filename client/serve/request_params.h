#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "client/serve/http_types.h"
#include "client/serve/server_limits.h"

// Query-string parameters shared by the paginated endpoints, checked at the edge: a bad value
// is an ApiError(400) naming the parameter, the value and the allowed range.

namespace hopsweep::serve {

struct PageRequest {
  std::size_t limit = 0;                // rows, 1..max_page_rows (default default_page_rows)
  std::uint64_t offset = 0;             // rows skipped, 0..max_offset
  std::optional<std::uint64_t> after;   // samples only: rows with idx > after (keyset, no scan)
};

PageRequest ParsePage(const HttpRequest& request, const ServerLimits& limits);

// An unsigned integer parameter in [lo, hi]; `fallback` when absent.
std::uint64_t UnsignedParam(const HttpRequest& request, const std::string& name, std::uint64_t fallback,
                            std::uint64_t lo, std::uint64_t hi);

// The where= filter text, at most limits.max_filter_chars.
std::string FilterParam(const HttpRequest& request, const ServerLimits& limits);

}  // namespace hopsweep::serve
