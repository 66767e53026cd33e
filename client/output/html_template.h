#pragma once

#include <kainjow/mustache.hpp>
#include <string>
#include <string_view>

// HTML from Mustache templates (Debian libkainjow-mustache-dev), the embedded files NAME.mustache
// of client/output/assets/. Every {{value}} is escaped by client::EscapeHtml (the same five
// characters everywhere); a raw {{{value}}} is only for a fragment our own renderers made (a
// table, an SVG, a section of the page), and each template says so where it uses one.

namespace hopsweep::client {

using TemplateData = kainjow::mustache::data;
using TemplateList = kainjow::mustache::list;

// The template NAME.mustache rendered with `data`. A missing or broken template is our own bug:
// it throws std::logic_error.
std::string RenderTemplate(std::string_view name, const TemplateData& data);

}  // namespace hopsweep::client
