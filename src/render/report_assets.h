// the report pages' style and scripts (src/render/report/), compiled in: a page carries them
#ifndef HBAL_RENDER_REPORT_ASSETS_H_
#define HBAL_RENDER_REPORT_ASSETS_H_

namespace hbal {

const char* ReportStyle();      // report.css
const char* RunReportScript();  // report.js
const char* TableScript();      // table.js

}  // namespace hbal

#endif  // HBAL_RENDER_REPORT_ASSETS_H_
