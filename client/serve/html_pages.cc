#include "client/serve/dashboard.h"
#include "client/serve/html_escape.h"
#include "client/serve/html_render.h"
#include "client/serve/request_params.h"
#include "client/serve/sample_query.h"
#include "client/serve/sweep_json_views.h"

// The three pages. Each renders from what is at hand at once — the sweep rows, the board, the
// views cache — and never waits on a computation: what is not computed yet is a placeholder
// that dashboard.js fills in when the JSON API has it.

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

// One field the JS updates: <span data-f="NAME">TEXT</span>.
std::string Field(const std::string& name, const std::string& text) {
  return "<span data-f=\"" + name + "\">" + EscapeHtml(text) + "</span>";
}

std::string Progress(const ordered_json& s) {
  const std::uint64_t done = s["done"].is_null() ? 0 : s["done"].get<std::uint64_t>();
  return "<progress data-f=\"bar\" max=\"" + std::to_string(std::max<std::uint64_t>(1, s["total"].get<std::uint64_t>())) +
         "\" value=\"" + std::to_string(done) + "\"></progress>";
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

HttpReply SweepsPage(ServeContext& cx) {
  std::string html = "<h1>Sweeps</h1>\n<p class=\"note\">" + EscapeHtml(cx.store.path()) + "</p>\n";
  html += "<div class=\"scroll\"><table id=\"sweeps\"><thead><tr><th>id</th><th>name</th><th>owner</th><th>state</th><th>progress</th><th>done / total</th>"
          "<th>failed</th><th title=\"samples computed more than once: duplicates + refused batches\">recomputed</th>"
          "<th>rate</th><th>ETA</th><th>created</th><th>finished</th></tr></thead><tbody>\n";
  StorePool::Lease store = cx.store.Acquire();
  for (const store::SweepRow& row : store->Sweeps()) {
    const ordered_json s = SweepSummaryJson(cx, row);
    const std::string url = "/sweeps/" + EscapeUrlComponent(row.id);
    html += "<tr data-sweep-id=\"" + EscapeHtml(row.id) + "\"><td><a href=\"" + EscapeHtml(url) + "\">" +
            EscapeHtml(row.id) + "</a></td><td class=\"name\">" + EscapeHtml(row.name) + "</td><td class=\"owner\">" +
            EscapeHtml(row.owner) + "</td><td>" +
            Field("state", Text(s["state"])) + "</td><td>" + Progress(s) + "</td><td>" + Field("done", Text(s["done"])) +
            " / " + Field("total", Text(s["total"])) + "</td><td>" + Field("failed", Text(s["failed"])) + "</td><td>" +
            Field("recomputed", Text(s["recomputed_samples"])) + "</td><td>" + Field("rate", Rate(s)) + "</td><td>" + Field("eta", Eta(s)) + "</td><td>" +
            EscapeHtml(FormatTime(row.created_at)) + "</td><td>" + Field("finished", FormatTime(row.finished_at)) +
            "</td></tr>\n";
  }
  html += "</tbody></table></div>\n";
  if (cx.control.allowed) {
    html += "<section id=\"submit-section\"><h2>Submit a sweep</h2><textarea id=\"submit-spec\" rows=\"12\" "
            "placeholder=\"the spec's TOML text\"></textarea><p><label>token <input id=\"token\" type=\"password\" "
            "autocomplete=\"off\"></label> <button id=\"submit\" type=\"button\">submit</button> "
            "<span id=\"submit-result\"></span></p></section>\n";
  }
  return Page(cx, {"sweeps", "sweeps", "", false}, html);
}

std::string LiveSection(const ordered_json& s, bool control) {
  std::string html = "<section id=\"live\"><h2>Progress</h2><p>" + Progress(s) + " " + Field("done", Text(s["done"])) +
                     " / " + Field("total", Text(s["total"])) + " points, " + Field("failed", Text(s["failed"])) +
                     " without a gait; state " + Field("state", Text(s["state"])) + "; " + Field("rate", Rate(s)) +
                     " ETA " + Field("eta", Eta(s)) + " <span class=\"note\">(" +
                     Field("source", Text(s["progress_source"])) + ")</span></p><p>" +
                     Field("recomputed", Text(s["recomputed_samples"])) + " samples computed more than once (" +
                     Field("duplicates", Text(s["duplicates"])) + " duplicates, " +
                     Field("refused", Text(s["refused_samples"])) + " in batches refused: not from the job's holder)</p>";
  if (control) html += "<p><button id=\"cancel\" type=\"button\">cancel this sweep</button> <span id=\"cancel-result\"></span></p>";
  return html + "</section>\n<section id=\"workers-section\"><h2>Workers</h2><div id=\"workers\"><p class=\"note\">asking…</p></div></section>\n";
}

// A table of the views with its pager; a placeholder while nothing is computed.
std::string ViewTable(const std::string& id, const std::string& what, const TableView* table, std::size_t limit) {
  const std::string endpoint = "/api/sweeps/" + EscapeUrlComponent(id) + "/" + what;
  std::string html = "<div id=\"" + what + "\" class=\"table-view\" data-endpoint=\"" + EscapeHtml(endpoint) +
                     "\" data-limit=\"" + std::to_string(limit) + "\" data-offset=\"0\" data-total=\"" +
                     std::to_string(table ? table->rows.size() : 0) + "\">";
  if (!table) return html + "<p class=\"pending\">computing…</p></div>\n";
  return html + RenderTable(table->columns, table->rows, 0, limit) + "</div>\n";
}

HttpReply SweepPage(ServeContext& cx, const std::string& id) {
  StorePool::Lease store = cx.store.Acquire();
  const std::optional<store::SweepRow> row = store->Sweep(id);
  if (!row) return Page(cx, {"unknown sweep", "error", "", false}, "<h1>Unknown sweep</h1><p>No sweep " + EscapeHtml(id) + " in this database.</p>", 404);
  const ordered_json s = SweepSummaryJson(cx, *row);
  const auto views = cx.views.Get(id);
  const std::string query_url = "/sweeps/" + EscapeUrlComponent(id) + "/query";
  const std::string csv_url = "/api/sweeps/" + EscapeUrlComponent(id) + "/samples.csv";
  std::string html = "<h1 class=\"name\">" + EscapeHtml(row->name) + "</h1>\n<p class=\"desc\">" +
                     EscapeHtml(SpecDescription(row->spec_text)) + "</p>\n<p>sweep " + EscapeHtml(id) + " · created " +
                     EscapeHtml(FormatTime(row->created_at)) + " · <a href=\"" + EscapeHtml(query_url) +
                     "\">query its samples</a> · <a href=\"" + EscapeHtml(csv_url) + "\">all samples as CSV</a></p>\n";
  if (!row->message.empty()) html += "<p class=\"note\">" + EscapeHtml(row->message) + "</p>\n";
  html += LiveSection(s, cx.control.allowed);
  char stamp[64] = "";
  if (views) std::snprintf(stamp, sizeof stamp, "%llu:%.3f", static_cast<unsigned long long>(views->done), views->computed_at_s);
  html += "<section id=\"views\" data-stamp=\"" + std::string(stamp) + "\">";
  html += "<p id=\"views-status\" class=\"note\">" +
          EscapeHtml(views ? "computed from " + std::to_string(views->done) + " stored points at " +
                                 FormatTime(views->computed_at_s)
                           : "tables and plots are being computed") + "</p>\n";
  // A screenful per table on the page; the API's default page is larger.
  const std::size_t limit = std::min<std::size_t>(25, cx.limits.default_page_rows);
  html += "<h2>Per-cell optima</h2>\n" + ViewTable(id, "optima", views ? &views->optima : nullptr, limit);
  html += "<h2>Errors of the paper's formulas (cf. Table 1)</h2>\n<div id=\"error-summaries\">";
  if (views) {
    for (const TitledTable& t : views->error_summaries) {
      html += "<h3>" + EscapeHtml(t.title) + "</h3>" + RenderTable(t.table.columns, t.table.rows);
    }
  }
  html += "</div>\n" + ViewTable(id, "errors", views ? &views->errors : nullptr, limit);
  html += "<h2>Fits</h2>\n<div id=\"fits\">" + (views ? RenderFits(views->fits) : "<p class=\"pending\">computing…</p>") + "</div>\n";
  html += "<h2>Plots</h2>\n<div id=\"plots\">" +
          (views ? RenderPlots(id, views->plots, views->computed_at_s) : "<p class=\"pending\">computing…</p>") + "</div>\n";
  html += "<ul id=\"notes\">";
  if (views) {
    for (const std::string& n : views->notes) html += "<li class=\"note\">" + EscapeHtml(n) + "</li>";
  }
  html += "</ul></section>\n<section><h2>Spec</h2><pre id=\"spec\">" + EscapeHtml(row->spec_text) + "</pre></section>\n";
  return Page(cx, {row->name, "sweep", id, false}, html);
}

HttpReply QueryPage(ServeContext& cx, const std::string& id, const HttpRequest& request) {
  StorePool::Lease store = cx.store.Acquire();
  const std::optional<store::SweepRow> row = store->Sweep(id);
  if (!row) return Page(cx, {"unknown sweep", "error", "", false}, "<h1>Unknown sweep</h1><p>No sweep " + EscapeHtml(id) + " in this database.</p>", 404);
  const std::string where = request.Param("where");
  const std::string base = "/sweeps/" + EscapeUrlComponent(id) + "/query";
  std::string html = "<h1>Samples of <a class=\"name\" href=\"/sweeps/" + EscapeHtml(EscapeUrlComponent(id)) + "\">" +
                     EscapeHtml(row->name) + "</a></h1>\n<form method=\"get\" action=\"" + EscapeHtml(base) +
                     "\"><textarea name=\"where\" rows=\"2\" id=\"where\" placeholder=\"e.g. h &gt; 0.65 and ehat &lt; 6\">" +
                     EscapeHtml(where) + "</textarea><br><label>rows per page <input name=\"limit\" type=\"number\" min=\"1\" max=\"" +
                     std::to_string(cx.limits.max_page_rows) + "\" value=\"" +
                     EscapeHtml(request.Param("limit", std::to_string(cx.limits.default_page_rows))) +
                     "\"></label> <button type=\"submit\">run</button></form>\n<details><summary>filter grammar</summary><p>"
                     "The <code>--where</code> of <code>hopsweep query</code>: comparisons (= != &lt; &lt;= &gt; &gt;=) of a "
                     "column with a number or a 'text', joined by and, or, not and parentheses. Columns: ";
  for (const std::string& c : store::ResultsStore::QueryColumns()) html += "<code>" + EscapeHtml(c) + "</code> ";
  html += "</p></details>\n";
  int status = 200;
  try {
    const PageRequest page = ParsePage(request, cx.limits);
    const SamplePage rows = QuerySamples(*store, id, FilterParam(request, cx.limits), page);
    const std::string keep = "where=" + EscapeUrlComponent(where) + "&limit=" + std::to_string(page.limit);
    html += "<p id=\"query-summary\">" + std::to_string(rows.rows.size()) + " rows" +
            (rows.more ? " (more follow)" : "") + " · <a id=\"csv\" href=\"" +
            EscapeHtml("/api/sweeps/" + EscapeUrlComponent(id) + "/samples.csv?where=" + EscapeUrlComponent(where)) +
            "\">download every matching row as CSV</a></p>\n<div id=\"query-results\">" +
            RenderTable(rows.columns, rows.rows) + "</div>\n";
    if (rows.next_after) {
      html += "<p><a id=\"next\" href=\"" + EscapeHtml(base + "?" + keep + "&after=" + std::to_string(*rows.next_after)) +
              "\">next page</a></p>\n";
    }
  } catch (const ApiError& e) {
    status = e.status();
    html += "<p class=\"error\" id=\"query-error\">" + EscapeHtml(e.what()) + "</p>\n";
  }
  return Page(cx, {"query " + row->name, "query", id, false}, html, status);
}

}  // namespace

HttpReply HandlePage(ServeContext& cx, const Route& route, const HttpRequest& request) {
  switch (route.kind) {
    case RouteKind::kSweepsPage: return SweepsPage(cx);
    case RouteKind::kSweepPage: return SweepPage(cx, route.sweep_id);
    case RouteKind::kQueryPage: return QueryPage(cx, route.sweep_id, request);
    default: throw ApiError(404, "no such page: " + request.path);
  }
}

}  // namespace hopsweep::serve
