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

}  // namespace hopsweep::client::report
