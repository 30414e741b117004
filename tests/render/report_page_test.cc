// the report pages escape what a scenario names: no text of a run becomes markup or script.
#include "render/report_page.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hbal {
namespace {

TEST(ReportPage, EscapesNamesAndKeepsTheDataInsideItsScript) {
  RunReport report;
  report.name = "<script>alert(1)</script>";
  report.yaml = "name: \"a & b\"";
  report.expectations.push_back({"x<y", 1.5, 2, true});
  report.columns = {"time", "q1</script><b>"};
  report.rows = {{0, 1}, {0.5, std::nan("")}};
  report.duration = 1;
  const std::string page = RunReportPage(report);
  EXPECT_EQ(page.find("<script>alert(1)"), std::string::npos);
  EXPECT_NE(page.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(page.find("a &amp; b"), std::string::npos);
  EXPECT_NE(page.find("data-name=\"x&lt;y\""), std::string::npos);
  // the column's "</script>" cannot end the data early; a nan is json's null
  EXPECT_EQ(page.find("q1</script>"), std::string::npos);
  EXPECT_NE(page.find("[0.5,null]"), std::string::npos);
  EXPECT_NE(page.find(kReportGenerator), std::string::npos);
}

TEST(ReportPage, TableLinksArePercentEncodedRelativePaths) {
  ReportTable table;
  table.title = "t";
  table.columns = {"point"};
  table.cells = {{"0"}};
  table.row_links = {"points/a b\"c/report.html"};
  const std::string page = ReportTablePage(table);
  EXPECT_NE(page.find("href=\"points/a%20b%22c/report.html\""), std::string::npos);
}

}  // namespace
}  // namespace hbal
