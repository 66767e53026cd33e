#include "client/output/html_template.h"
#include "client/serve/dashboard.h"
#include "client/serve/design_views.h"
#include "client/serve/html_escape.h"
#include "client/serve/html_render.h"
#include "client/serve/request_params.h"
#include "client/serve/sample_query.h"
#include "client/serve/sweep_json_views.h"

// The pages, from their templates (client/output/assets/*_page.mustache). Each renders
// from what is at hand at once — the sweep rows, the board, the views cache — and never waits
// on a computation: what is not computed yet is a placeholder that dashboard.js fills in when
// the JSON API has it. The one exception is a stored design (the list on the sweeps page, and
// /designs/ID): its search is replayed from its stored evaluations at each request, a read of
// their few samples per evaluation (milliseconds; no gait is solved again).

namespace hopsweep::serve {
namespace {

using nlohmann::ordered_json;

std::string Text(const ordered_json& v) { return v.is_null() ? "" : CellText(v); }

std::string Rate(const ordered_json& s) {
  return s["samples_per_s"].is_null() ? "" : CellText(s["samples_per_s"]) + "/s";
}

std::string Eta(const ordered_json& s) {
  if (s["eta_s"].is_null()) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f s", s["eta_s"].get<double>());
  return buffer;
}

// The progress fields the JS updates (data-f), as their first text.
void SetProgress(client::TemplateData& data, const ordered_json& s) {
  data.set("state", Text(s["state"]));
  data.set("bar_max", std::to_string(std::max<std::uint64_t>(1, s["total"].get<std::uint64_t>())));
  data.set("bar_value", std::to_string(s["done"].is_null() ? 0 : s["done"].get<std::uint64_t>()));
  data.set("done", Text(s["done"]));
  data.set("total", Text(s["total"]));
  data.set("failed", Text(s["failed"]));
  data.set("recomputed", Text(s["recomputed_samples"]));
  data.set("duplicates", Text(s["duplicates"]));
  data.set("refused", Text(s["refused_samples"]));
  data.set("rate", Rate(s));
  data.set("eta", Eta(s));
  data.set("source", Text(s["progress_source"]));
}

HttpReply Page(ServeContext& cx, const PageFrame& frame, const std::string& main, int status = 200) {
  PageFrame f = frame;
  f.control = cx.control.allowed;
  HttpReply reply = HtmlReply(RenderPage(f, main), status);
  reply.headers.emplace_back("Content-Security-Policy",
                             "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self'; "
                             "connect-src 'self'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'");
  reply.headers.emplace_back("Cache-Control", "no-cache");
  return reply;
}

HttpReply UnknownSweep(ServeContext& cx, const std::string& id) {
  return Page(cx, {"unknown sweep", "error", "", false}, client::RenderTemplate("unknown_sweep", client::TemplateData("id", id)), 404);
}

HttpReply SweepsPage(ServeContext& cx) {
  client::TemplateList sweeps;
  StorePool::Lease store = cx.store.Acquire();
  for (const store::SweepRow& row : store->Sweeps()) {
    const ordered_json s = SweepSummaryJson(cx, row);
    client::TemplateData sweep;
    sweep.set("id", row.id);
    sweep.set("url", "/sweeps/" + EscapeUrlComponent(row.id));
    sweep.set("name", row.name);
    sweep.set("owner", row.owner);
    SetProgress(sweep, s);
    sweep.set("created", FormatTime(row.created_at));
    sweep.set("finished", FormatTime(row.finished_at));
    sweeps.push_back(sweep);
  }
  client::TemplateList designs;
  for (const ordered_json& d : DesignListJson(*store)) {
    client::TemplateData design;
    design.set("id", d["id"].get<std::string>());
    design.set("url", "/designs/" + EscapeUrlComponent(d["id"].get<std::string>()));
    design.set("name", d["name"].get<std::string>());
    design.set("objective", d["objective"].get<std::string>());
    design.set("evaluations", d["finished"].get<bool>() ? Text(d["evaluations"]) : "not finished");
    design.set("ehat", d["ehat"].is_null() ? "none" : Text(d["ehat"]));
    designs.push_back(design);
  }
  client::TemplateData data;
  data.set("db", cx.store.path());
  data.set("sweeps", sweeps);
  data.set("has_designs", !designs.empty());
  data.set("designs", designs);
  data.set("control", cx.control.allowed);
  return Page(cx, {"sweeps", "sweeps", "", false}, client::RenderTemplate("sweeps_page", data));
}

// A table of the views with its pager; a placeholder while nothing is computed.
std::string ViewTable(const std::string& id, const std::string& what, const TableView* table, std::size_t limit) {
  client::TemplateData data;
  data.set("what", what);
  data.set("endpoint", "/api/sweeps/" + EscapeUrlComponent(id) + "/" + what);
  data.set("limit", std::to_string(limit));
  data.set("total", std::to_string(table ? table->rows.size() : 0));
  data.set("ready", table != nullptr);
  if (table) data.set("table", RenderTable(table->columns, table->rows, 0, limit));
  return client::RenderTemplate("view_table", data);
}

HttpReply SweepPage(ServeContext& cx, const std::string& id) {
  StorePool::Lease store = cx.store.Acquire();
  const std::optional<store::SweepRow> row = store->Sweep(id);
  if (!row) return UnknownSweep(cx, id);
  const ordered_json s = SweepSummaryJson(cx, *row);
  const auto views = cx.views.Get(id);
  client::TemplateData data;
  data.set("name", row->name);
  data.set("description", SpecDescription(row->spec_text));
  data.set("id", id);
  data.set("created", FormatTime(row->created_at));
  data.set("query_url", "/sweeps/" + EscapeUrlComponent(id) + "/query");
  data.set("csv_url", "/api/sweeps/" + EscapeUrlComponent(id) + "/samples.csv");
  data.set("has_message", !row->message.empty());
  data.set("message", row->message);
  SetProgress(data, s);
  data.set("control", cx.control.allowed);
  char stamp[64] = "";
  if (views) std::snprintf(stamp, sizeof stamp, "%llu:%.3f", static_cast<unsigned long long>(views->done), views->computed_at_s);
  data.set("stamp", std::string(stamp));
  data.set("views_status", views ? "computed from " + std::to_string(views->done) + " stored points at " +
                                       FormatTime(views->computed_at_s)
                                 : "tables and plots are being computed");
  // A screenful per table on the page; the API's default page is larger.
  const std::size_t limit = std::min<std::size_t>(25, cx.limits.default_page_rows);
  data.set("optima", ViewTable(id, "optima", views ? &views->optima : nullptr, limit));
  data.set("errors", ViewTable(id, "errors", views ? &views->errors : nullptr, limit));
  client::TemplateList summaries, notes;
  data.set("ready", views != nullptr);
  if (views) {
    for (const TitledTable& t : views->error_summaries) {
      client::TemplateData summary;
      summary.set("title", t.title);
      summary.set("table", RenderTable(t.table.columns, t.table.rows));
      summaries.push_back(summary);
    }
    data.set("fits", RenderFits(views->fits));
    data.set("plots", RenderPlots(id, views->plots, views->computed_at_s));
    for (const std::string& n : views->notes) notes.push_back(n);
  }
  data.set("summaries", summaries);
  data.set("notes", notes);
  data.set("spec", row->spec_text);
  return Page(cx, {row->name, "sweep", id, false}, client::RenderTemplate("sweep_page", data));
}

HttpReply DesignPage(ServeContext& cx, const std::string& id) {
  const std::optional<design::StoredDesign> d = FindDesign(*cx.store.Acquire(), id);
  if (!d) {
    return Page(cx, {"unknown design", "error", "", false},
                client::RenderTemplate("unknown_design", client::TemplateData("id", id)), 404);
  }
  return Page(cx, {"design " + d->row.name, "design", "", false}, DesignPageHtml(*d));
}

HttpReply QueryPage(ServeContext& cx, const std::string& id, const HttpRequest& request) {
  StorePool::Lease store = cx.store.Acquire();
  const std::optional<store::SweepRow> row = store->Sweep(id);
  if (!row) return UnknownSweep(cx, id);
  const std::string where = request.Param("where");
  const std::string base = "/sweeps/" + EscapeUrlComponent(id) + "/query";
  client::TemplateData data;
  data.set("id_url", EscapeUrlComponent(id));
  data.set("name", row->name);
  data.set("base", base);
  data.set("where", where);
  data.set("max_rows", std::to_string(cx.limits.max_page_rows));
  data.set("limit", request.Param("limit", std::to_string(cx.limits.default_page_rows)));
  client::TemplateList columns;
  for (const std::string& c : store::ResultsStore::QueryColumns()) columns.push_back(c);
  data.set("columns", columns);
  int status = 200;
  try {
    const PageRequest page = ParsePage(request, cx.limits);
    const SamplePage rows = QuerySamples(*store, id, FilterParam(request, cx.limits), page);
    const std::string keep = "where=" + EscapeUrlComponent(where) + "&limit=" + std::to_string(page.limit);
    data.set("ok", true);
    data.set("count", std::to_string(rows.rows.size()));
    data.set("more", rows.more);
    data.set("csv_url", "/api/sweeps/" + EscapeUrlComponent(id) + "/samples.csv?where=" + EscapeUrlComponent(where));
    data.set("table", RenderTable(rows.columns, rows.rows));
    data.set("has_next", rows.next_after.has_value());
    if (rows.next_after) data.set("next_url", base + "?" + keep + "&after=" + std::to_string(*rows.next_after));
  } catch (const ApiError& e) {
    status = e.status();
    data.set("ok", false);
    data.set("error", std::string(e.what()));
  }
  return Page(cx, {"query " + row->name, "query", id, false}, client::RenderTemplate("query_page", data), status);
}

}  // namespace

HttpReply HandlePage(ServeContext& cx, const Route& route, const HttpRequest& request) {
  switch (route.kind) {
    case RouteKind::kSweepsPage: return SweepsPage(cx);
    case RouteKind::kSweepPage: return SweepPage(cx, route.sweep_id);
    case RouteKind::kQueryPage: return QueryPage(cx, route.sweep_id, request);
    case RouteKind::kDesignPage: return DesignPage(cx, route.sweep_id);
    default: throw ApiError(404, "no such page: " + request.path);
  }
}

}  // namespace hopsweep::serve
