#include "client/report/html.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <cstdlib>

#include "client/output/html_escape.h"
#include "client/output/number_text.h"

namespace hopsweep::client::report {
namespace {

std::string Short(double v) { return NumberText("%.5g", v); }

std::string Short(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return text;
  return Short(v);
}

std::string CellHtml(const nlohmann::ordered_json& cell) {
  if (cell.is_null()) return "";
  if (cell.is_number()) return Short(cell.get<double>());
  if (cell.is_string()) return Escape(Short(cell.get<std::string>()));
  return Escape(cell.dump());
}

}  // namespace

std::string Escape(const std::string& text) { return EscapeHtml(text); }

std::string Base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string out(Encoder(bytes.begin()), Encoder(bytes.end()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

std::string HtmlTable(const std::vector<std::string>& header, const std::vector<Row>& rows) {
  // Wide tables (the errors of every formula) scroll sideways instead of running off the page.
  std::string html = "<div class=\"wide\"><table>\n<tr>";
  for (const std::string& h : header) html += "<th>" + Escape(h) + "</th>";
  html += "</tr>\n";
  for (const Row& row : rows) {
    html += "<tr>";
    for (const auto& cell : row) html += "<td>" + CellHtml(cell) + "</td>";
    html += "</tr>\n";
  }
  return html + "</table></div>\n";
}

std::string Note(const std::string& text) { return "<p class=\"note\">" + Escape(text) + "</p>\n"; }

std::string Figure(const std::string& png_bytes, const std::string& caption) {
  return "<figure><img alt=\"" + Escape(caption) + "\" src=\"data:image/png;base64," + Base64(png_bytes) +
         "\"><figcaption>" + Escape(caption) + "</figcaption></figure>\n";
}

namespace {

// The report's styles, inline so the page stands alone.
constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
    "table{border-collapse:collapse;font-size:0.85em;margin:0.5em 0}"
    "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#eee}"
    "pre{background:#f6f6f6;padding:0.5em;overflow-x:auto}img{max-width:100%}"
    ".note{color:#555;font-style:italic}figure{margin:1em 0}.wide{overflow-x:auto}";

}  // namespace

std::string Page(const std::string& sweep_id, const std::string& sections, const std::vector<std::string>& files) {
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>hopsweep report " +
                     Escape(sweep_id) + "</title><style>" + kStyle + "</style></head><body>\n" + sections;
  html += "<h2>Files</h2>\n<ul>";
  for (const std::string& f : files) html += "<li>" + Escape(f) + "</li>";
  html += "</ul>\n</body></html>\n";
  return html;
}

}  // namespace hopsweep::client::report
