#include "client/serve/html_render.h"

#include <cstdio>
#include <ctime>

#include "client/serve/html_escape.h"

namespace hopsweep::serve {

std::string RenderPage(const PageFrame& f, const std::string& main_html) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
         "<title>" + EscapeHtml(f.title) + " - hopsweep</title>"
         "<link rel=\"stylesheet\" href=\"/assets/dashboard.css\">"
         "<script src=\"/assets/dashboard.js\" defer></script>"
         "<script src=\"/assets/explore.js\" defer></script></head>\n"
         "<body data-page=\"" + EscapeHtml(f.page) + "\" data-sweep=\"" + EscapeHtml(f.sweep_id) +
         "\" data-control=\"" + (f.control ? "1" : "0") + "\">\n"
         "<header><a href=\"/\">hopsweep</a> dashboard <span class=\"mode\">" +
         (f.control ? "control enabled" : "read-only") + "</span></header>\n<main>\n" + main_html +
         "</main>\n</body></html>\n";
}

std::string CellText(const nlohmann::json& cell) {
  if (cell.is_null()) return "";
  if (cell.is_boolean()) return cell.get<bool>() ? "yes" : "no";
  if (cell.is_number_integer() || cell.is_number_unsigned()) return cell.dump();
  if (cell.is_number()) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", cell.get<double>());
    return buffer;
  }
  if (cell.is_string()) return cell.get<std::string>();
  return cell.dump();
}

std::string RenderTable(const std::vector<std::string>& columns, const nlohmann::json& rows, std::size_t offset,
                        std::size_t limit, const std::string& css_class) {
  std::string html = "<div class=\"scroll\"><table" + (css_class.empty() ? "" : " class=\"" + css_class + "\"") +
                     "><thead><tr>";
  for (const std::string& c : columns) html += "<th data-col=\"" + EscapeHtml(c) + "\">" + EscapeHtml(c) + "</th>";
  html += "</tr></thead><tbody>\n";
  const std::size_t end = limit == 0 ? rows.size() : std::min(rows.size(), offset + limit);
  for (std::size_t r = offset; r < end; ++r) {
    html += "<tr>";
    for (const auto& cell : rows[r]) html += "<td>" + EscapeHtml(CellText(cell)) + "</td>";
    html += "</tr>\n";
  }
  return html + "</tbody></table></div>\n";
}

std::string RenderPlots(const std::string& sweep_id, const std::vector<PlotView>& plots, double version) {
  std::string html;
  char v[32];
  std::snprintf(v, sizeof v, "%.3f", version);
  for (const PlotView& p : plots) {
    if (p.svg.empty()) {
      html += "<p class=\"note\">" + EscapeHtml(p.caption + ": not drawn: " + p.note) + "</p>\n";
      continue;
    }
    const std::string url = "/api/sweeps/" + EscapeUrlComponent(sweep_id) + "/plots/" + p.name + ".svg?v=" + v;
    html += "<figure class=\"plot\" data-plot=\"" + EscapeHtml(p.name) + "\"><img src=\"" + EscapeHtml(url) +
            "\" alt=\"" + EscapeHtml(p.caption) + "\" width=\"500\" height=\"340\" loading=\"lazy\" decoding=\"async\"><figcaption>" +
            EscapeHtml(p.caption) + "</figcaption></figure>\n";
  }
  return html;
}

std::string RenderFits(const std::vector<FitView>& fits) {
  std::string html;
  for (const FitView& f : fits) {
    html += "<h3>" + EscapeHtml(f.name) + "</h3>\n";
    if (!f.note.empty()) {
      html += "<p class=\"note\">not fitted: " + EscapeHtml(f.note) + "</p>\n";
      continue;
    }
    if (!f.coefficients.rows.empty()) html += RenderTable(f.coefficients.columns, f.coefficients.rows);
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& [key, value] : f.summary.items()) {
      if (key == "coefficients") continue;
      const nlohmann::json cell = value.is_primitive() ? nlohmann::json::parse(value.dump()) : nlohmann::json(value.dump());
      rows.push_back({key, cell});
    }
    html += RenderTable({"field", "value"}, rows, 0, 0, "kv");
  }
  return html;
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
