#include "client/report/html.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include "client/output/embedded_files.h"
#include "client/output/html_table.h"
#include "client/output/html_template.h"

namespace hopsweep::client::report {

std::string Base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string out(Encoder(bytes.begin()), Encoder(bytes.end()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

std::string HtmlTable(const std::vector<std::string>& header, const std::vector<Row>& rows) {
  nlohmann::json cells = nlohmann::json::array();
  for (const Row& row : rows) cells.push_back(nlohmann::json(row));
  return client::HtmlTable(header, cells);
}

std::string Note(const std::string& text) { return RenderTemplate("note", TemplateData("text", text)); }

std::string Heading(int level, const std::string& text) {
  TemplateData data;
  data.set("level", std::to_string(level));
  data.set("text", text);
  return RenderTemplate("heading", data);
}

std::string Preformatted(const std::string& text) { return RenderTemplate("pre", TemplateData("text", text)); }

std::string Figure(const std::string& png_bytes, const std::string& caption) {
  TemplateData data;
  data.set("caption", caption);
  data.set("base64", Base64(png_bytes));
  return RenderTemplate("figure", data);
}

std::string Page(const std::string& sweep_id, const std::string& sections, const std::vector<std::string>& files) {
  TemplateList names;
  for (const std::string& f : files) names.push_back(TemplateData("name", f));
  TemplateData data;
  data.set("sweep_id", sweep_id);
  data.set("style", std::string(*OutputAsset("hopsweep.css")));
  data.set("sections", sections);
  data.set("files", names);
  return RenderTemplate("report_page", data);
}

}  // namespace hopsweep::client::report
