#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "client/output/html_table.h"
#include "client/serve/sweep_views.h"

// Pieces of the dashboard's HTML: the page frame, tables and figures. Every piece of text
// that comes from a user or the database is a template value, escaped by the template engine.

namespace hopsweep::serve {

struct PageFrame {
  std::string title;       // text, escaped here
  std::string page;        // data-page: sweeps | sweep | query (the JS's switch)
  std::string sweep_id;    // data-sweep, when the page is about one
  bool control = false;    // data-control: submit/cancel shown
};

std::string RenderPage(const PageFrame& frame, const std::string& main_html);

using client::CellText;  // the one cell text of every table (client/output/html_table.h)

// client::HtmlTable (the report's too) of rows [offset, offset + limit) of `table` (all when
// limit is 0), with th data-col attributes the JS sorts by.
// css_class: "kv" for two-column field/value tables (values left-aligned, long ones wrapped).
std::string RenderTable(const std::vector<std::string>& columns, const nlohmann::json& rows, std::size_t offset = 0,
                        std::size_t limit = 0, const std::string& css_class = "");

// A <figure> per drawn plot (an <img> of its SVG URL, loaded when scrolled near: a dozen
// 200 KB figures below the tables would hold the page's load for seconds), a note for each
// one not drawn.
std::string RenderPlots(const std::string& sweep_id, const std::vector<PlotView>& plots, double version);

std::string RenderFits(const std::vector<FitView>& fits);

// Unix time as "YYYY-MM-DD HH:MM:SS UTC"; "" for 0.
std::string FormatTime(double unix_s);

}  // namespace hopsweep::serve
