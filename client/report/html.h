#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

// The pieces of `hopsweep report`'s HTML page, each from a template (client/output/assets/):
// headings, tables, notes, preformatted text and embedded images; a section is its pieces one
// after another. The page is self-contained (no external resources).

namespace hopsweep::client::report {

std::string Base64(const std::string& bytes);

// A table through client::HtmlTable, the dashboard's: numbers (and text that reads as one) to
// its one format, 6 significant digits (the CSVs keep every digit).
using Row = std::vector<nlohmann::ordered_json>;
std::string HtmlTable(const std::vector<std::string>& header, const std::vector<Row>& rows);

std::string Note(const std::string& text);
// <hLEVEL>text</hLEVEL> and <pre>text</pre>, text escaped (assets/heading.mustache, pre.mustache).
std::string Heading(int level, const std::string& text);
std::string Preformatted(const std::string& text);

// A PNG as an <img> with a data URI, captioned.
std::string Figure(const std::string& png_bytes, const std::string& caption);

// The whole page (assets/report_page.mustache): its head (title and the stylesheet the
// dashboard shares, inline), the sections, and the list of the files written beside it.
std::string Page(const std::string& sweep_id, const std::string& sections, const std::vector<std::string>& files);

}  // namespace hopsweep::client::report
