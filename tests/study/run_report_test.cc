// the report's series: bounded whatever the run's length, the drawn columns only, the first and
// the last row kept.
#include "study/run_report.h"

#include <gtest/gtest.h>

namespace hbal {
namespace {

TEST(ReportSeries, KeepsTheDrawnColumnsInBoundedRowsWithTheLast) {
  ReportSeries series(/*duration=*/20.0, /*max_rows=*/600);
  series.Columns({"time", "controller", "q1", "q2", "qred1", "com_x", "com_z", "xi_y",
                  "fz_left_foot", "copx_left_foot"});
  const std::vector<std::string> drawn = {"time", "q1", "q2", "com_x", "xi_y", "fz_left_foot"};
  EXPECT_EQ(series.columns(), drawn);
  const int steps = 20000;  // 20 s of 1 ms steps
  for (int i = 0; i <= steps; ++i) {
    const double t = i * 1e-3;
    series.Row({t, 0, 10 + t, 20 + t, 30, 40 + t, 50, 60 + t, 70 + t, 80});
  }
  const auto& rows = series.rows();
  // at most one row per duration / max_rows, and the latest: 601 and one more
  EXPECT_LE(rows.size(), 602u);
  EXPECT_GE(rows.size(), 590u);  // and not far fewer: a chart's 600 pixels each have a row
  EXPECT_EQ(rows.front()[0], 0.0);
  EXPECT_DOUBLE_EQ(rows.back()[0], 20.0);
  EXPECT_DOUBLE_EQ(rows.back()[1], 30.0);  // q1 = 10 + t: the row's own values, reordered
  EXPECT_DOUBLE_EQ(rows.back()[5], 90.0);  // fz_left_foot = 70 + t
  for (size_t i = 1; i + 1 < rows.size(); ++i) {
    EXPECT_GE(rows[i][0] - rows[i - 1][0], 20.0 / 600 - 1e-12) << i;
  }
}

}  // namespace
}  // namespace hbal
