// a run's report.html (render/report_page.h) from its scenario, outcome and files, with the
// trajectory's rows decimated as the run makes them.
#ifndef HBAL_STUDY_RUN_REPORT_H_
#define HBAL_STUDY_RUN_REPORT_H_

#include <string>
#include <vector>

#include "render/scenario_recorder.h"
#include "scenario/scenario.h"
#include "study/run_folder.h"

namespace hbal {

// the trajectory's columns the page draws (time, q, the com and capture point, the feet's
// vertical forces), in rows at least duration / max_rows apart (the first and the last kept):
// what a 600-pixel chart shows, in memory bounded by max_rows whatever the run's length
class ReportSeries {
 public:
  explicit ReportSeries(double duration, int max_rows = 600) : spacing_(duration / max_rows) {}
  void Columns(const std::vector<std::string>& columns);
  void Row(const std::vector<double>& row);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }

 private:
  double spacing_;
  std::vector<int> kept_;  // the trajectory's columns drawn
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
  double anchor_ = 0;          // time of the last row kept for its spacing
  bool provisional_ = false;   // rows_.back() is only the latest row, closer than the spacing
};

// FOLDER/report.html, atomically; files: the run's plots that exist, by name
void WriteRunReport(const Scenario& scenario, const RunOutcome& outcome,
                    const ReportSeries& series, const std::vector<std::string>& plots,
                    bool trajectory, const std::string& path);

}  // namespace hbal

#endif  // HBAL_STUDY_RUN_REPORT_H_
