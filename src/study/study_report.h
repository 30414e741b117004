// a study's report.html: its figure, the table of its points (sortable), and a link to each
// point's run report (render/report_page.h).
#ifndef HBAL_STUDY_STUDY_REPORT_H_
#define HBAL_STUDY_STUDY_REPORT_H_

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/study_file.h"

namespace hbal {

// OUT/report.html from results.json's columns and rows (study_results.cc), atomically
void WriteStudyReport(const Study& study, const std::vector<std::string>& columns,
                      const nlohmann::json& rows, const std::string& out);

// a cell's text: a number to 6 digits, a string as it is, null as empty
std::string CellText(const nlohmann::json& value);

}  // namespace hbal

#endif  // HBAL_STUDY_STUDY_REPORT_H_
