#include "client/output/html_template.h"

#include <stdexcept>

#include "client/output/embedded_files.h"
#include "client/output/html_escape.h"

namespace hopsweep::client {

// Parsed at each call: the templates are a few hundred bytes (microseconds to parse), and a
// kainjow::mustache object is not safe to render from two threads at once (its render is not
// const), which the dashboard's would be.
std::string RenderTemplate(std::string_view name, const TemplateData& data) {
  const std::string file = std::string(name) + ".mustache";
  const std::optional<std::string_view> text = OutputAsset(file);
  if (!text) throw std::logic_error("no embedded template " + file);
  kainjow::mustache::mustache m{std::string(*text)};
  if (!m.is_valid()) throw std::logic_error("template " + file + ": " + m.error_message());
  m.set_custom_escape([](const std::string& s) { return EscapeHtml(s); });
  std::string html = m.render(data);
  if (!m.is_valid()) throw std::logic_error("template " + file + ": " + m.error_message());
  return html;
}

}  // namespace hopsweep::client
