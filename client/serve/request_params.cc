#include "client/serve/request_params.h"

#include <cctype>

namespace hopsweep::serve {

std::uint64_t UnsignedParam(const HttpRequest& request, const std::string& name, std::uint64_t fallback,
                            std::uint64_t lo, std::uint64_t hi) {
  if (!request.HasParam(name)) return fallback;
  const std::string text = request.Param(name);
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  bool digits = !text.empty() && text.size() <= 19;
  for (char ch : text) digits = digits && std::isdigit(static_cast<unsigned char>(ch));
  if (!digits) throw ApiError(400, name + " = '" + text + "' is not allowed: expected an integer " + range);
  const std::uint64_t value = std::stoull(text);
  if (value < lo || value > hi) throw ApiError(400, name + " = " + text + " is not allowed: expected " + range);
  return value;
}

PageRequest ParsePage(const HttpRequest& request, const ServerLimits& limits) {
  PageRequest page;
  page.limit = UnsignedParam(request, "limit", limits.default_page_rows, 1, limits.max_page_rows);
  page.offset = UnsignedParam(request, "offset", 0, 0, limits.max_offset);
  if (request.HasParam("after")) page.after = UnsignedParam(request, "after", 0, 0, UINT64_MAX >> 1);
  if (page.after && page.offset) throw ApiError(400, "give offset or after, not both");
  return page;
}

std::string FilterParam(const HttpRequest& request, const ServerLimits& limits) {
  std::string where = request.Param("where");
  if (where.size() > limits.max_filter_chars) {
    throw ApiError(400, "where is " + std::to_string(where.size()) + " characters long: at most " +
                            std::to_string(limits.max_filter_chars) + " are allowed");
  }
  return where;
}

}  // namespace hopsweep::serve
