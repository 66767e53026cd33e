#include "client/serve/html_render.h"

#include <cstdio>
#include <ctime>

#include "client/output/html_table.h"
#include "client/output/html_template.h"
#include "client/serve/html_escape.h"

namespace hopsweep::serve {

std::string RenderPage(const PageFrame& f, const std::string& main_html) {
  client::TemplateData data;
  data.set("title", f.title);
  data.set("page", f.page);
  data.set("sweep_id", f.sweep_id);
  data.set("control", f.control ? "1" : "0");
  data.set("mode", f.control ? "control enabled" : "read-only");
  data.set("main", main_html);
  return client::RenderTemplate("dashboard_page", data);
}

std::string RenderTable(const std::vector<std::string>& columns, const nlohmann::json& rows, std::size_t offset,
                        std::size_t limit, const std::string& css_class) {
  return client::HtmlTable(columns, rows, {offset, limit, css_class});
}

std::string RenderPlots(const std::string& sweep_id, const std::vector<PlotView>& plots, double version) {
  char v[32];
  std::snprintf(v, sizeof v, "%.3f", version);
  client::TemplateList list;
  for (const PlotView& p : plots) {
    client::TemplateData plot;
    plot.set("drawn", !p.svg.empty());
    plot.set("name", p.name);
    plot.set("caption", p.caption);
    plot.set("note", p.note);
    plot.set("url", "/api/sweeps/" + EscapeUrlComponent(sweep_id) + "/plots/" + p.name + ".svg?v=" + v);
    list.push_back(plot);
  }
  return client::RenderTemplate("plots", client::TemplateData("plots", list));
}

std::string RenderFits(const std::vector<FitView>& fits) {
  client::TemplateList list;
  for (const FitView& f : fits) {
    client::TemplateData fit;
    fit.set("name", f.name);
    fit.set("has_note", !f.note.empty());
    fit.set("note", f.note);
    if (f.note.empty()) {
      if (!f.coefficients.rows.empty()) fit.set("coefficients", RenderTable(f.coefficients.columns, f.coefficients.rows));
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& [key, value] : f.summary.items()) {
        if (key == "coefficients") continue;
        // A list (dropped_terms) is shown as its items, by CellText; "none" when it is empty.
        const nlohmann::json cell = value.is_array() && value.empty() ? nlohmann::json("none") : nlohmann::json::parse(value.dump());
        rows.push_back({key, cell});
      }
      fit.set("summary", RenderTable({"field", "value"}, rows, 0, 0, "kv"));
    }
    list.push_back(fit);
  }
  return client::RenderTemplate("fits", client::TemplateData("fits", list));
}

std::string FormatTime(double unix_s) {
  if (unix_s <= 0) return "";
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buffer;
}

}  // namespace hopsweep::serve
