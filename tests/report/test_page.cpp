// report/: the HTML page (escaping, tables with units, figures) and labels that render both in
// PLplot and in HTML.
#include <gtest/gtest.h>

#include "seaload/core/files.hpp"
#include "seaload/report/page.hpp"
#include "test_util.hpp"

using namespace seaload;

TEST(Page, TitleAndTextAreEscaped) {
  ReportPage page("<b>&");
  page.paragraph(HtmlText("a < b & \"c\"") << html_link("x.csv?a=1&b=2", "x & y") << Html{"&mdash;"});
  const std::string html = page.html();
  EXPECT_NE(html.find("<title>seaload: &lt;b&gt;&amp;</title>"), std::string::npos);
  EXPECT_NE(html.find("<h1>&lt;b&gt;&amp;</h1>"), std::string::npos);
  EXPECT_EQ(html.find("<b>&"), std::string::npos);
  EXPECT_NE(html.find("<p>a &lt; b &amp; &quot;c&quot;<a href=\"x.csv?a=1&amp;b=2\">x &amp; y</a>&mdash;</p>"), std::string::npos);
}

TEST(Page, TableHeadsCarryUnitsAndCellsAreEscaped) {
  ReportPage page("t");
  page.table({{{"acceleration", "m/s^2"}, {"name", ""}}, {{"1.5", "<i>"}, {"2", Html{"<i>ok</i>"}}}});
  const std::string html = page.html();
  EXPECT_NE(html.find("<tr><th>acceleration (m/s²)</th><th>name</th></tr>"), std::string::npos) << html;
  EXPECT_NE(html.find("<tr><td>1.5</td><td>&lt;i&gt;</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>2</td><td><i>ok</i></td></tr>"), std::string::npos);
  EXPECT_THROW(page.table({{{"a", ""}}, {{"1", "2"}}}), Error);  // a row that does not fit the columns
}

TEST(Page, FiguresReferToTheirFilesWithADescription) {
  ReportPage page("t");
  page.figure("raos/heave.png", "heave \"RAO\"");
  EXPECT_NE(page.html().find("<img src=\"raos/heave.png\" alt=\"heave &quot;RAO&quot;\">"), std::string::npos);
  test::TempDir dir;
  page.write(dir / "index.html");
  EXPECT_EQ(read_file(dir / "index.html"), page.html());
}

TEST(Labels, OneMarkupForPlotsAndPage) {
  EXPECT_EQ(plot_text("m/s^2/m"), "m/s#u2#d/m");
  EXPECT_EQ(html_label("m/s^2/m"), "m/s²/m");
  EXPECT_EQ(plot_text("S(ω) (m^2 s/rad), #1"), "S(ω) (m#u2#d s/rad), ##1");
  EXPECT_EQ(html_label("s^-1 <x>"), "s⁻¹ &lt;x&gt;");
  EXPECT_EQ(html_label("a^b"), "a^b");  // not a superscript: literal
  // No plotting escape ever reaches the page.
  EXPECT_EQ(html_label("m^3").find('#'), std::string::npos);
}
