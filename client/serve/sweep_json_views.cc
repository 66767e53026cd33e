#include "client/serve/sweep_json_views.h"

#include <toml++/toml.h>

#include "client/serve/html_escape.h"
#include "core/store/sweep_json.h"

namespace hopsweep::serve {

using nlohmann::ordered_json;

ordered_json SweepSummaryJson(ServeContext& cx, const store::SweepRow& row) {
  const std::optional<SweepLiveState> known = cx.board.Latest(row.id);
  const bool live = known && known->live() && cx.board.HasFreshLive(row.id);
  const protocol::Progress* p = known ? &known->progress : nullptr;
  ordered_json json = store::SweepToJson(row, p ? store::SweepCounts{p->done, p->failed} : store::SweepCounts{});
  if (!known) {  // not counted yet (DatabaseProgress does it within about a second)
    json["done"] = nullptr;
    json["failed"] = nullptr;
  }
  if (live) {  // the coordinator's counts run ahead of the committed ones
    json["state"] = protocol::Name(p->state);
    json["duplicates"] = p->duplicates;
    json["refused_samples"] = p->refused_samples;
    json["recomputed_samples"] = p->duplicates + p->refused_samples;
  }
  json["samples_per_s"] = live ? ordered_json(p->samples_per_s) : ordered_json();
  json["eta_s"] = live && !protocol::HasEnded(p->state) ? ordered_json(p->eta_s) : ordered_json();
  json["workers_alive"] = live ? ordered_json(p->workers_alive) : ordered_json();
  json["progress_source"] = live ? "live" : known ? "database" : "counting";
  return json;
}

ordered_json ViewsStatusJson(ServeContext& cx, const std::string& id, const std::shared_ptr<const SweepViews>& views) {
  const ViewsCache::Status s = cx.views.StatusOf(id);
  const char* phase = s.phase == ViewsCache::Phase::kReady       ? "ready"
                      : s.phase == ViewsCache::Phase::kComputing ? "computing"
                                                                 : "pending";
  ordered_json json = {{"status", phase}, {"recomputing", s.recomputing}};
  json["error"] = s.error.empty() ? ordered_json() : ordered_json(s.error);
  json["done"] = views ? ordered_json(views->done) : ordered_json();
  json["state"] = views ? ordered_json(protocol::Name(views->state)) : ordered_json();  // the sweep's, when computed
  json["computed_at"] = views ? ordered_json(views->computed_at_s) : ordered_json();
  json["compute_s"] = views ? ordered_json(views->compute_s) : ordered_json();
  return json;
}

ordered_json TableJson(const TableView& t) { return {{"columns", t.columns}, {"rows", t.rows}}; }

ordered_json TitledTableJson(const TitledTable& t) {
  return {{"title", t.title}, {"columns", t.table.columns}, {"rows", t.table.rows}};
}

ordered_json FitJson(const FitView& f) {
  return {{"name", f.name},
          {"coefficients", TableJson(f.coefficients)},
          {"summary", f.summary.is_null() ? ordered_json::object() : f.summary},
          {"note", f.note.empty() ? ordered_json() : ordered_json(f.note)}};
}

ordered_json PlotJson(const std::string& sweep_id, const PlotView& p) {
  return {{"name", p.name},
          {"kind", p.kind},
          {"caption", p.caption},
          {"url", p.svg.empty() ? ordered_json()
                                : ordered_json("/api/sweeps/" + EscapeUrlComponent(sweep_id) + "/plots/" + p.name + ".svg")},
          {"note", p.note.empty() ? ordered_json() : ordered_json(p.note)}};
}

ordered_json ServerInfoJson(ServeContext& cx) {
  const ServerLimits& l = cx.limits;
  return {{"read_only", !cx.control.allowed},
          {"live", cx.live != nullptr},
          {"domain", cx.live ? ordered_json(cx.live->domain_id()) : ordered_json()},
          {"database", cx.store.path()},
          {"limits",
           {{"default_page_rows", l.default_page_rows}, {"max_page_rows", l.max_page_rows},
            {"max_offset", l.max_offset}, {"max_filter_chars", l.max_filter_chars},
            {"max_csv_rows", l.max_csv_rows}, {"max_request_bytes", l.max_request_bytes},
            {"max_live_clients", l.max_live_clients}, {"threads", l.threads},
            {"recompute_interval_s", l.recompute_interval_s}}},
          {"views_cache_bytes", cx.views.bytes()}};
}

std::string SpecDescription(const std::string& spec_text) {
  try {
    const toml::table table = toml::parse(spec_text);
    return table["description"].value_or(std::string());
  } catch (const toml::parse_error&) {
    return "";
  }
}

}  // namespace hopsweep::serve
