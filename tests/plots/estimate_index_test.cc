#include "plots/estimate_index.h"

#include <gtest/gtest.h>

#include <string>

namespace adsbtrack {
namespace plots {
namespace {

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(EstimateIndex, ListsEveryAircraftWithCallsignSpanRowsAndFigures) {
  IndexPage page;
  page.estimates_name = "est.csv";
  page.overview = "overview.png";
  page.aircraft.push_back({"4ca97b", {"RYR12"}, 1533099600.0, 1533103325.0, 650, 2,
                           {"4ca97b_top.png", "4ca97b_altitude.png"}});
  page.aircraft.push_back({"440005", {}, 1533099600.0, 1533099660.0, 12, 1, {"440005_top.png"}});
  page.left_out = {{{"3c66a9", 7}}, 1500};
  const std::string html = IndexHtml(page);
  EXPECT_EQ(Count(html, "<tr class=\"aircraft\">"), 2u);
  EXPECT_NE(html.find("<td>4ca97b</td><td>RYR12</td>"), std::string::npos);
  EXPECT_NE(html.find("2018-08-01 05:00:00 to 06:02:05 UTC (1 h 02 min)"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"n\">650</td>"), std::string::npos);
  EXPECT_NE(html.find("<img class=\"thumb\" src=\"4ca97b_top.png\""), std::string::npos);
  EXPECT_NE(html.find("<a href=\"4ca97b_altitude.png\">"), std::string::npos);
  EXPECT_NE(html.find("src=\"overview.png\""), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"left_out\"><td>3c66a9</td><td class=\"n\">7</td>"),
            std::string::npos);
  EXPECT_NE(html.find("and 1499 more with fewer rows"), std::string::npos);
  EXPECT_NE(html.find("1500 left out"), std::string::npos);
}

TEST(EstimateIndex, EscapesEveryTextFromTheData) {
  EXPECT_EQ(HtmlEscape("<a href='x'>&\"</a>"), "&lt;a href=&#39;x&#39;&gt;&amp;&quot;&lt;/a&gt;");
  IndexPage page;
  page.estimates_name = "<b>.csv";
  page.aircraft.push_back({"<script>", {"A&B"}, 0.0, 600.0, 3, 1, {}});
  const std::string html = IndexHtml(page);
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_NE(html.find("A&amp;B"), std::string::npos);
  // t_s that are not UNIX clock times are shown as seconds.
  EXPECT_NE(html.find("t_s 0 to 600 s (10 min 0 s)"), std::string::npos);
}

}  // namespace
}  // namespace plots
}  // namespace adsbtrack
