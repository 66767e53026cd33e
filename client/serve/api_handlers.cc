#include <algorithm>
#include <numeric>

#include "client/design/design_json.h"
#include "client/serve/dashboard.h"
#include "client/serve/design_views.h"
#include "client/serve/explore_views.h"
#include "client/serve/request_params.h"
#include "client/serve/sample_query.h"
#include "client/serve/sse.h"
#include "client/serve/sweep_json_views.h"
#include "core/spec/sweep_spec.h"
#include "client/plot/sweep_data.h"
#include "core/store/sweep_json.h"

// The JSON API (docs/dashboard.md): every reply is JSON (or SVG, CSV, an event stream), every
// refusal a JSON error with a 4xx status.

namespace hopsweep::serve {
namespace {

using nlohmann::ordered_json;

store::SweepRow RequireSweep(ServeContext& cx, const std::string& id) {
  std::optional<store::SweepRow> row = cx.store.Acquire()->Sweep(id);
  if (!row) throw ApiError(404, "unknown sweep id " + id);
  return *row;
}

HttpReply Json(const ordered_json& json, int status = 200) {
  return JsonReply(json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), status);
}

// A page of a cached table, sorted on request by one column.
ordered_json TablePage(const TableView& table, const HttpRequest& request, const ServerLimits& limits) {
  const PageRequest page = ParsePage(request, limits);
  if (page.after) throw ApiError(400, "after= is for samples; tables take offset=");
  const std::string sort = request.Param("sort");
  const std::string order = request.Param("order", "asc");
  if (order != "asc" && order != "desc") throw ApiError(400, "order = '" + order + "' is not allowed: expected asc or desc");
  std::vector<std::size_t> rows(table.rows.size());
  std::iota(rows.begin(), rows.end(), 0);
  if (!sort.empty()) {
    const auto it = std::find(table.columns.begin(), table.columns.end(), sort);
    if (it == table.columns.end()) throw ApiError(400, "sort = '" + sort + "' is not a column of this table");
    const std::size_t c = static_cast<std::size_t>(it - table.columns.begin());
    // nulls last either way; JSON's own order otherwise (numbers by value, strings by text)
    std::stable_sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) {
      const auto& x = table.rows[a][c];
      const auto& y = table.rows[b][c];
      if (x.is_null() || y.is_null()) return !x.is_null() && y.is_null();
      return order == "asc" ? x < y : y < x;
    });
  }
  ordered_json out = {{"columns", table.columns}, {"total_rows", table.rows.size()}, {"offset", page.offset},
                      {"limit", page.limit}, {"sort", sort.empty() ? ordered_json() : ordered_json(sort)},
                      {"order", order}};
  nlohmann::json page_rows = nlohmann::json::array();
  for (std::size_t i = page.offset; i < rows.size() && page_rows.size() < page.limit; ++i) {
    page_rows.push_back(table.rows[rows[i]]);
  }
  out["rows"] = ordered_json(page_rows);
  return out;
}

HttpReply SweepsList(ServeContext& cx) {
  ordered_json list = ordered_json::array();
  StorePool::Lease store = cx.store.Acquire();
  for (const store::SweepRow& row : store->Sweeps()) list.push_back(SweepSummaryJson(cx, row));
  return Json(list);
}

HttpReply DesignsList(ServeContext& cx) { return Json(DesignListJson(*cx.store.Acquire())); }

// The object `hopsweep design ID --db FILE --json` prints, by its one codec.
HttpReply OneDesign(ServeContext& cx, const std::string& id) {
  const std::optional<design::StoredDesign> d = FindDesign(*cx.store.Acquire(), id);
  if (!d) throw ApiError(404, "unknown design id " + id);
  return JsonReply(design::DesignRunToJson(d->spec, d->run).dump());
}

HttpReply OneSweep(ServeContext& cx, const std::string& id) {
  StorePool::Lease store = cx.store.Acquire();
  const std::optional<store::SweepRow> row = store->Sweep(id);
  if (!row) throw ApiError(404, "unknown sweep id " + id);
  ordered_json json = SweepSummaryJson(cx, *row);
  json["description"] = SpecDescription(row->spec_text);
  json["spec"] = row->spec_text;
  json["job_size"] = row->job_size;
  ordered_json quarantined = ordered_json::array();
  for (const store::QuarantinedJob& q : store->Quarantined(id)) {
    quarantined.push_back({{"job", q.job}, {"crashes", q.crashes}, {"error", q.error}});
  }
  json["quarantined"] = quarantined;
  json["views"] = ViewsStatusJson(cx, id, cx.views.Get(id));
  return Json(json);
}

HttpReply CachedTable(ServeContext& cx, const Route& route, const HttpRequest& request) {
  RequireSweep(cx, route.sweep_id);
  const auto views = cx.views.Get(route.sweep_id);
  static const TableView kEmpty;
  const TableView& table = !views ? kEmpty : route.kind == RouteKind::kOptima ? views->optima : views->errors;
  ordered_json json = TablePage(table, request, cx.limits);
  if (route.kind == RouteKind::kErrors) {
    ordered_json summaries = ordered_json::array();
    if (views) {
      for (const TitledTable& s : views->error_summaries) summaries.push_back(TitledTableJson(s));
    }
    json["summaries"] = summaries;
  }
  json["views"] = ViewsStatusJson(cx, route.sweep_id, views);
  return Json(json);
}

HttpReply Fits(ServeContext& cx, const std::string& id) {
  RequireSweep(cx, id);
  const auto views = cx.views.Get(id);
  ordered_json fits = ordered_json::array();
  if (views) {
    for (const FitView& f : views->fits) fits.push_back(FitJson(f));
  }
  return Json({{"fits", fits}, {"views", ViewsStatusJson(cx, id, views)}});
}

HttpReply Plots(ServeContext& cx, const std::string& id) {
  RequireSweep(cx, id);
  const auto views = cx.views.Get(id);
  ordered_json plots = ordered_json::array(), notes = ordered_json::array();
  if (views) {
    for (const PlotView& p : views->plots) plots.push_back(PlotJson(id, p));
    for (const std::string& n : views->notes) notes.push_back(n);
  }
  return Json({{"plots", plots}, {"notes", notes}, {"views", ViewsStatusJson(cx, id, views)}});
}

HttpReply SvgReply(std::string svg) {
  HttpReply reply;
  reply.content_type = "image/svg+xml";
  reply.body = std::move(svg);
  // Opened on its own, an SVG is a document: nothing in it may run.
  reply.headers.emplace_back("Content-Security-Policy", "default-src 'none'; style-src 'unsafe-inline'");
  reply.headers.emplace_back("Cache-Control", "no-cache");
  return reply;
}

HttpReply PlotSvg(ServeContext& cx, const Route& route) {
  RequireSweep(cx, route.sweep_id);
  const auto views = cx.views.Get(route.sweep_id);
  if (!views) {
    HttpReply reply = ErrorReply(503, "the plots of " + route.sweep_id + " are being computed");
    reply.headers.emplace_back("Retry-After", "2");
    return reply;
  }
  for (const PlotView& p : views->plots) {
    if (p.name != route.name) continue;
    if (p.svg.empty()) return ErrorReply(404, "plot " + p.name + " is not drawn: " + p.note);
    return SvgReply(p.svg);
  }
  return ErrorReply(404, "sweep " + route.sweep_id + " has no plot named " + route.name);
}

HttpReply DesignPlot(ServeContext& cx, const Route& route) {
  const std::optional<design::StoredDesign> d = FindDesign(*cx.store.Acquire(), route.sweep_id);
  if (!d) throw ApiError(404, "unknown design id " + route.sweep_id);
  return SvgReply(DesignFigureSvg(*d, route.name));
}

HttpReply Cells(ServeContext& cx, const std::string& id) {
  RequireSweep(cx, id);
  const auto views = cx.views.Get(id);
  static const TableView kEmpty;
  const TableView& table = views ? views->cells : kEmpty;
  return Json({{"columns", table.columns}, {"rows", ordered_json(table.rows)},
               {"varying", views ? views->varying : std::vector<std::string>{}},
               {"views", ViewsStatusJson(cx, id, views)}});
}

// A few cells' curves straight from the store (so they follow a running sweep), each thinned
// to at most points= samples: what a page asks for stays bounded however large the sweep.
HttpReply Curves(ServeContext& cx, const std::string& id, const HttpRequest& request) {
  RequireSweep(cx, id);
  constexpr std::size_t kMaxCells = 64, kMaxPoints = 5000;
  const std::size_t points = UnsignedParam(request, "points", 400, 4, kMaxPoints);
  std::vector<std::int64_t> cells;
  const std::string list = request.Param("cells");
  for (std::size_t start = 0; start < list.size();) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    std::size_t used = 0;
    long long cell = -1;
    try { cell = std::stoll(item, &used); } catch (const std::exception&) { used = 0; }
    if (item.empty() || used != item.size() || cell < 0) throw ApiError(400, "cells = '" + list + "': expected cell ids separated by commas");
    cells.push_back(cell);
    start = comma + 1;
  }
  if (cells.empty()) throw ApiError(400, "cells= is needed: the ids of the cells to draw (GET .../cells lists them)");
  if (cells.size() > kMaxCells) {
    throw ApiError(400, std::to_string(cells.size()) + " cells asked for: at most " + std::to_string(kMaxCells) + " per request");
  }
  const auto samples = plot::ReadSamples(*cx.store.Acquire(), id, cells);
  ordered_json curves = ordered_json::array();
  static const std::vector<plot::SamplePoint> kNone;
  for (std::int64_t cell : cells) {
    const auto it = samples.find(cell);
    curves.push_back(CurveJson(cell, it == samples.end() ? kNone : it->second, points));
  }
  return Json({{"points_per_curve", points}, {"curves", curves}});
}

HttpReply Samples(ServeContext& cx, const std::string& id, const HttpRequest& request) {
  RequireSweep(cx, id);
  const PageRequest page = ParsePage(request, cx.limits);
  const std::string where = FilterParam(request, cx.limits);
  const SamplePage rows = QuerySamples(*cx.store.Acquire(), id, where, page);
  return Json({{"columns", rows.columns}, {"rows", rows.rows}, {"limit", page.limit}, {"offset", page.offset},
               {"after", page.after ? ordered_json(*page.after) : ordered_json()}, {"more", rows.more},
               {"next_after", rows.next_after ? ordered_json(*rows.next_after) : ordered_json()}});
}

HttpReply SamplesCsv(ServeContext& cx, const std::string& id, const HttpRequest& request) {
  RequireSweep(cx, id);
  const store::SqlFilter filter = CompileWhere(FilterParam(request, cx.limits));  // a 400 before any byte
  HttpReply reply;
  reply.content_type = "text/csv; charset=utf-8";
  reply.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + id + ".csv\"");
  reply.headers.emplace_back("X-Hopsweep-Max-Rows", std::to_string(cx.limits.max_csv_rows));
  reply.stream = [&cx, id, filter](const ChunkWriter& write) {
    StreamSamplesCsv(*cx.store.Acquire(), id, filter, cx.limits.max_csv_rows, write);
  };
  return reply;
}

// An event stream; refused with 503 beyond max_live_clients (each holds a server thread).
HttpReply Events(ServeContext& cx, std::vector<std::string> ids, bool one_sweep) {
  if (cx.live_clients.load() >= cx.limits.max_live_clients) {
    HttpReply reply = ErrorReply(503, "too many open live views (" + std::to_string(cx.limits.max_live_clients) +
                                          "): close one, or start hopsweep serve with a larger --max-live-clients");
    reply.headers.emplace_back("Retry-After", "5");
    return reply;
  }
  if (one_sweep) {
    RequireSweep(cx, ids[0]);
  } else {
    for (const store::SweepRow& row : cx.store.Acquire()->Sweeps()) {
      if (!protocol::HasEnded(row.state)) ids.push_back(row.id);
    }
  }
  HttpReply reply;
  reply.content_type = "text/event-stream";
  reply.headers.emplace_back("Cache-Control", "no-cache");
  LiveStreamOptions options;
  if (one_sweep) options.sweep_ids = ids;
  options.max_duration_s = cx.limits.live_stream_max_s;
  reply.stream = [&cx, ids, options](const ChunkWriter& write) {
    ++cx.live_clients;
    for (const std::string& id : ids) cx.board.Watch(id, +1);
    try {
      RunLiveStream(cx.board, options, write);
    } catch (...) {
      for (const std::string& id : ids) cx.board.Watch(id, -1);
      --cx.live_clients;
      throw;
    }
    for (const std::string& id : ids) cx.board.Watch(id, -1);
    --cx.live_clients;
  };
  return reply;
}

HttpReply Workers(ServeContext& cx, const std::string& id) {
  RequireSweep(cx, id);
  if (!cx.live) {
    return Json({{"available", false},
                 {"reason", "no DDS domain given: start hopsweep serve with --domain to see the workers"},
                 {"workers", ordered_json::array()}});
  }
  const WorkersView w = cx.live->Workers();
  return Json({{"available", w.available}, {"reason", w.reason}, {"workers", w.workers},
               {"workers_alive", w.workers_alive ? ordered_json(*w.workers_alive) : ordered_json()},
               {"ignored_messages", w.ignored_messages ? ordered_json(*w.ignored_messages) : ordered_json()},
               {"fetched_at", w.fetched_at_s}});
}

LiveLink& RequireLive(ServeContext& cx) {
  if (!cx.live) throw ApiError(503, "no coordinator to ask: start hopsweep serve with --domain (and --dds-profile)");
  return *cx.live;
}

HttpReply Submit(ServeContext& cx, const HttpRequest& request) {
  if (request.body.empty()) throw ApiError(400, "the request body is empty: send the spec's TOML text");
  spec::ParseSpec(request.body, "submitted spec", {});  // SpecError -> 400, never sent
  const ControlOutcome out = RequireLive(cx).Submit("submitted spec", request.body);
  if (!out.ok) throw ApiError(400, "the coordinator refused the spec: " + out.error);
  return Json(out.submitted, 201);
}

HttpReply Cancel(ServeContext& cx, const std::string& id) {
  RequireSweep(cx, id);
  const ControlOutcome out = RequireLive(cx).Cancel(id);
  if (!out.ok) throw ApiError(409, "the coordinator did not cancel " + id + ": " + out.error);
  return Json({{"cancelled", id}});
}

}  // namespace

HttpReply HandleApi(ServeContext& cx, const Route& route, const HttpRequest& request) {
  switch (route.kind) {
    case RouteKind::kServerInfo: return Json(ServerInfoJson(cx));
    case RouteKind::kSweeps: return SweepsList(cx);
    case RouteKind::kSubmit: return Submit(cx, request);
    case RouteKind::kEventsAll: return Events(cx, {}, false);
    case RouteKind::kSweep: return OneSweep(cx, route.sweep_id);
    case RouteKind::kCancel: return Cancel(cx, route.sweep_id);
    case RouteKind::kOptima:
    case RouteKind::kErrors: return CachedTable(cx, route, request);
    case RouteKind::kFits: return Fits(cx, route.sweep_id);
    case RouteKind::kSamples: return Samples(cx, route.sweep_id, request);
    case RouteKind::kSamplesCsv: return SamplesCsv(cx, route.sweep_id, request);
    case RouteKind::kEvents: return Events(cx, {route.sweep_id}, true);
    case RouteKind::kWorkers: return Workers(cx, route.sweep_id);
    case RouteKind::kPlots: return Plots(cx, route.sweep_id);
    case RouteKind::kPlot: return PlotSvg(cx, route);
    case RouteKind::kCells: return Cells(cx, route.sweep_id);
    case RouteKind::kCurves: return Curves(cx, route.sweep_id, request);
    case RouteKind::kDesigns: return DesignsList(cx);
    case RouteKind::kDesign: return OneDesign(cx, route.sweep_id);
    case RouteKind::kDesignPlot: return DesignPlot(cx, route);
    default: throw ApiError(404, "no such endpoint: " + request.path);
  }
}

}  // namespace hopsweep::serve
