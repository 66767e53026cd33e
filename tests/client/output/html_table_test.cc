#include <gtest/gtest.h>

#include <string>

#include "client/output/html_table.h"
#include "client/output/html_template.h"

namespace hopsweep::client {
namespace {

using nlohmann::json;

TEST(HtmlTable, EveryValueIsEscapedWithTheOneEscape) {
  const std::string html = HtmlTable({"a\"b"}, json::array({json::array({"<script>x</script> & 'q'"})}));
  EXPECT_EQ(html.find("<script>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>&lt;script&gt;x&lt;/script&gt; &amp; &#39;q&#39;</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<th data-col=\"a&quot;b\">a&quot;b</th>"), std::string::npos) << html;
}

TEST(HtmlTable, OneMarkupWithUnitsAndARowWindow) {
  const json rows = json::array({json::array({1, 0.5}), json::array({2, 0.25}), json::array({3, 0.125})});
  const std::string html = HtmlTable(std::vector<TableColumn>{{"n", ""}, {"h", "m"}}, rows, {1, 1, "kv"});
  EXPECT_EQ(html,
            "<div class=\"scroll\"><table class=\"kv\"><thead><tr><th data-col=\"n\">n</th>"
            "<th data-col=\"h\">h (m)</th></tr></thead><tbody>\n<tr><td>2</td><td>0.25</td></tr>\n"
            "</tbody></table></div>\n");
}

TEST(CellText, OneNumberFormatForNumbersAndNumericText) {
  EXPECT_EQ(CellText(1.0 / 3.0), "0.333333");
  EXPECT_EQ(CellText("0.1234567891"), "0.123457");  // the report's %.10g text
  EXPECT_EQ(CellText(123456789), "123456789");      // integers keep every digit
  EXPECT_EQ(CellText("slip"), "slip");
  EXPECT_EQ(CellText(true), "yes");
  EXPECT_EQ(CellText(nullptr), "");
}

TEST(CellText, AListIsReadableTextNotJson) {
  EXPECT_EQ(CellText(json::array({"m^2", "k L"})), "m^2, k L");
  EXPECT_EQ(CellText(json::array()), "");
}

TEST(HtmlTemplate, ARawFragmentIsInsertedAsItIsAndAValueEscaped) {
  TemplateData data;
  data.set("title", "<b>");
  data.set("main", "<p>ours</p>\n");
  const std::string page = RenderTemplate("dashboard_page", data);
  EXPECT_NE(page.find("<title>&lt;b&gt; - hopsweep</title>"), std::string::npos) << page;
  EXPECT_NE(page.find("<main>\n<p>ours</p>\n</main>"), std::string::npos) << page;
  EXPECT_THROW(RenderTemplate("no_such_template", data), std::logic_error);
}

}  // namespace
}  // namespace hopsweep::client
