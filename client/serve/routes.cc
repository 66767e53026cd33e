#include "client/serve/routes.h"

#include <cctype>
#include <vector>

namespace hopsweep::serve {
namespace {

std::vector<std::string_view> Split(std::string_view path) {
  std::vector<std::string_view> parts;
  std::size_t start = 1;  // path begins with '/'
  while (start <= path.size()) {
    const std::size_t slash = path.find('/', start);
    const std::size_t end = slash == std::string_view::npos ? path.size() : slash;
    parts.push_back(path.substr(start, end - start));
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  if (!parts.empty() && parts.back().empty()) parts.pop_back();  // one trailing slash
  return parts;
}

RouteMatch Found(RouteKind kind, std::string_view id = {}, std::string_view name = {}) {
  return {Route{kind, std::string(id), std::string(name)}, RouteError::kNotFound, ""};
}

RouteMatch NotFound() { return {std::nullopt, RouteError::kNotFound, ""}; }

// A route that exists for `method` only; anything else on the path is 405.
RouteMatch Only(std::string_view want, std::string_view method, RouteMatch match) {
  if (method == want || (want == "GET" && method == "HEAD")) return match;
  return {std::nullopt, RouteError::kMethodNotAllowed, std::string(want)};
}

// NAME.svg with NAME a safe name: a plot's segment.
bool IsSvgName(std::string_view segment) {
  return segment.size() > 4 && segment.substr(segment.size() - 4) == ".svg" &&
         IsSafeName(segment.substr(0, segment.size() - 4));
}

RouteMatch UnderSweep(std::string_view method, std::string_view id, const std::vector<std::string_view>& rest) {
  if (rest.empty()) return Only("GET", method, Found(RouteKind::kSweep, id));
  if (rest.size() == 1) {
    const std::string_view what = rest[0];
    if (what == "cancel") return Only("POST", method, Found(RouteKind::kCancel, id));
    if (what == "optima") return Only("GET", method, Found(RouteKind::kOptima, id));
    if (what == "errors") return Only("GET", method, Found(RouteKind::kErrors, id));
    if (what == "fits") return Only("GET", method, Found(RouteKind::kFits, id));
    if (what == "samples") return Only("GET", method, Found(RouteKind::kSamples, id));
    if (what == "samples.csv") return Only("GET", method, Found(RouteKind::kSamplesCsv, id));
    if (what == "events") return Only("GET", method, Found(RouteKind::kEvents, id));
    if (what == "workers") return Only("GET", method, Found(RouteKind::kWorkers, id));
    if (what == "plots") return Only("GET", method, Found(RouteKind::kPlots, id));
    if (what == "cells") return Only("GET", method, Found(RouteKind::kCells, id));
    if (what == "curves") return Only("GET", method, Found(RouteKind::kCurves, id));
    return NotFound();
  }
  if (rest.size() == 2 && rest[0] == "plots" && IsSvgName(rest[1])) {
    return Only("GET", method, Found(RouteKind::kPlot, id, rest[1].substr(0, rest[1].size() - 4)));
  }
  return NotFound();
}

}  // namespace

bool IsSafeName(std::string_view s) {
  if (s.empty() || s.size() > 128 || s == "." || s == "..") return false;
  for (char ch : s) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '_' && ch != '-') return false;
  }
  return true;
}

RouteMatch MatchRoute(std::string_view method, std::string_view path) {
  if (path.empty() || path[0] != '/') return NotFound();
  const std::vector<std::string_view> parts = Split(path);
  for (std::string_view p : parts) {
    if (p.empty()) return NotFound();  // "//" never names anything
  }
  if (parts.empty()) return Only("GET", method, Found(RouteKind::kSweepsPage));
  if (parts[0] == "assets") {
    if (parts.size() != 2 || !IsSafeName(parts[1])) return NotFound();
    return Only("GET", method, Found(RouteKind::kAsset, {}, parts[1]));
  }
  if (parts[0] == "sweeps") {
    if (parts.size() < 2 || !IsSafeName(parts[1])) return NotFound();
    if (parts.size() == 2) return Only("GET", method, Found(RouteKind::kSweepPage, parts[1]));
    if (parts.size() == 3 && parts[2] == "query") return Only("GET", method, Found(RouteKind::kQueryPage, parts[1]));
    return NotFound();
  }
  if (parts[0] == "designs") {
    if (parts.size() != 2 || !IsSafeName(parts[1])) return NotFound();
    return Only("GET", method, Found(RouteKind::kDesignPage, parts[1]));
  }
  if (parts[0] != "api" || parts.size() < 2) return NotFound();
  if (parts[1] == "designs") {
    if (parts.size() == 2) return Only("GET", method, Found(RouteKind::kDesigns));
    if (!IsSafeName(parts[2])) return NotFound();
    if (parts.size() == 3) return Only("GET", method, Found(RouteKind::kDesign, parts[2]));
    if (parts.size() != 5 || parts[3] != "plots" || !IsSvgName(parts[4])) return NotFound();
    return Only("GET", method, Found(RouteKind::kDesignPlot, parts[2], parts[4].substr(0, parts[4].size() - 4)));
  }
  if (parts.size() == 2 && parts[1] == "server") return Only("GET", method, Found(RouteKind::kServerInfo));
  if (parts.size() == 2 && parts[1] == "events") return Only("GET", method, Found(RouteKind::kEventsAll));
  if (parts[1] != "sweeps") return NotFound();
  if (parts.size() == 2) {
    if (method == "POST") return Found(RouteKind::kSubmit);
    if (method != "GET" && method != "HEAD") return {std::nullopt, RouteError::kMethodNotAllowed, "GET, POST"};
    return Found(RouteKind::kSweeps);
  }
  if (!IsSafeName(parts[2])) return NotFound();
  return UnderSweep(method, parts[2], {parts.begin() + 3, parts.end()});
}

}  // namespace hopsweep::serve
