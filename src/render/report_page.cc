#include "render/report_page.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "model/util/xml_escape.h"
#include "render/report_assets.h"

namespace hbal {
namespace {

// a relative path as an href: every byte but the unreserved ones and '/' percent-encoded
std::string Href(const std::string& path) {
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char code[4];
      std::snprintf(code, sizeof(code), "%%%02X", c);
      out += code;
    }
  }
  return out;
}

std::string Number(double value, const char* format) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char text[40];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

std::string Head(const std::string& title) {
  return std::string("<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<meta name=\"viewport\" content=\"width=device-width, "
                     "initial-scale=1\">\n") +
         kReportGenerator + "\n<title>" + XmlEscape(title) + "</title>\n<style>\n" + ReportStyle() +
         "</style>\n</head>\n<body>\n";
}

// json inside a script element: "</" never closes it early
std::string ScriptJson(const nlohmann::json& json) {
  std::string text = json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<') {
      out += "\\u003c";
    } else {
      out += text[i];
    }
  }
  return out;
}

// the page's series as json: rows of numbers to 6 digits (a chart's pixel is 1/600 of its
// range), null for what is not finite (json has no nan)
std::string SeriesJson(const RunReport& report) {
  std::string rows = "[";
  for (size_t r = 0; r < report.rows.size(); ++r) {
    rows += r ? ",[" : "[";
    for (size_t i = 0; i < report.rows[r].size(); ++i) {
      const double v = report.rows[r][i];
      rows += (i ? "," : "") + (std::isfinite(v) ? Number(v, "%.6g") : std::string("null"));
    }
    rows += "]";
  }
  rows += "]";
  nlohmann::json pushes = nlohmann::json::array();
  for (const auto& [start, end] : report.pushes) pushes.push_back({start, end});
  nlohmann::json rest = {{"columns", report.columns}, {"pushes", pushes},
                         {"switches", report.switches}, {"duration", report.duration}};
  std::string text = ScriptJson(rest);
  return text.substr(0, text.size() - 1) + ",\"rows\":" + rows + "}";
}

std::string ExpectationTable(const std::vector<ReportRow>& rows) {
  std::string html =
      "<div class=\"scroll\"><table id=\"expectations\">\n<thead><tr><th>expectation</th>"
      "<th>value</th><th>limit</th><th>verdict</th></tr></thead>\n<tbody>\n";
  for (const ReportRow& row : rows) {
    html += "<tr data-name=\"" + XmlEscape(row.name) + "\" data-value=\"" +
            Number(row.value, "%.17g") + "\" data-limit=\"" + Number(row.limit, "%.17g") +
            "\" data-passed=\"" + (row.passed ? "true" : "false") + "\"><td>" + XmlEscape(row.name) +
            "</td><td>" + Number(row.value, "%.6g") + "</td><td>" + Number(row.limit, "%.6g") +
            "</td><td class=\"" + (row.passed ? "ok\">ok" : "fail\">FAIL") + "</td></tr>\n";
  }
  return html + "</tbody></table></div>\n";
}

std::string Lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += XmlEscape(line) + "\n";
  return text;
}

}  // namespace

std::string RunReportPage(const RunReport& r) {
  std::string html = Head(r.name + ": " + (r.passed ? "passed" : "FAILED"));
  html += "<header>\n<h1>" + XmlEscape(r.name) + "</h1>\n<span class=\"verdict " +
          (r.passed ? "passed\">passed" : "failed\">FAILED") + "</span>\n<p class=\"meta\">" +
          "scenario " + XmlEscape(r.scenario) + " &middot; robot " + XmlEscape(r.robot) +
          " &middot; MuJoCo " + XmlEscape(r.mujoco_version) + " &middot; " +
          Number(r.duration, "%.3g") + " s";
  for (const std::string& set : r.overrides) html += " &middot; --set " + XmlEscape(set);
  html += "</p>\n</header>\n<section>\n<h2>Run</h2>\n";
  if (!r.video.empty()) {
    html += "<video id=\"video\" src=\"" + Href(r.video) +
            "\" controls muted playsinline preload=\"metadata\"></video>\n";
  }
  html += "<div class=\"cursor\"><label for=\"cursor\">time</label><input type=\"range\" "
          "id=\"cursor\" min=\"0\" max=\"" + Number(r.duration, "%.17g") +
          "\" step=\"0.001\" value=\"0\"><output id=\"cursor-time\">0.000 s</output></div>\n"
          "<p class=\"meta\">pushes shaded, controller switches dashed; a click on a chart "
          "moves the cursor</p>\n<div id=\"charts\" class=\"charts\"></div>\n</section>\n";
  html += "<section>\n<h2>Expectations</h2>\n" + ExpectationTable(r.expectations) +
          "</section>\n<section>\n<h2>Console summary</h2>\n<pre id=\"console\">" +
          Lines(r.console) + "</pre>\n</section>\n";
  if (!r.filmstrip.empty()) {
    html += "<section>\n<h2>Filmstrip</h2>\n<img src=\"" + Href(r.filmstrip) +
            "\" alt=\"filmstrip\">\n</section>\n";
  }
  if (!r.plots.empty()) {
    html += "<section>\n<h2>Plots</h2>\n<div class=\"plots\">\n";
    for (const std::string& plot : r.plots) {
      html += "<figure><a href=\"" + Href(plot) + "\"><img src=\"" + Href(plot) + "\" alt=\"" +
              XmlEscape(plot) + "\"></a><figcaption>" + XmlEscape(plot) + "</figcaption></figure>\n";
    }
    html += "</div>\n</section>\n";
  }
  html += "<section>\n<h2>Files</h2>\n<ul>\n";
  for (const auto& [path, what] : r.links) {
    html += "<li><a href=\"" + Href(path) + "\">" + XmlEscape(path) + "</a>: " + XmlEscape(what) +
            "</li>\n";
  }
  html += "</ul>\n</section>\n<section>\n<h2>Scenario</h2>\n<pre id=\"scenario\">" +
          XmlEscape(r.yaml) + "</pre>\n</section>\n";
  html += "<script type=\"application/json\" id=\"run-data\">" + SeriesJson(r) +
          "</script>\n<script>\n" + RunReportScript() + "</script>\n</body>\n</html>\n";
  return html;
}

std::string ReportTablePage(const ReportTable& t) {
  std::string html = Head(t.title);
  html += "<header>\n<h1>" + XmlEscape(t.title) + "</h1>\n";
  for (const std::string& line : t.lines) html += "<p class=\"meta\">" + XmlEscape(line) + "</p>\n";
  html += "</header>\n";
  for (const std::string& figure : t.figures) {
    html += "<figure><a href=\"" + Href(figure) + "\"><img src=\"" + Href(figure) + "\" alt=\"" +
            XmlEscape(figure) + "\"></a></figure>\n";
  }
  html += "<div class=\"scroll\"><table id=\"points\">\n<thead><tr>";
  for (const std::string& column : t.columns) html += "<th>" + XmlEscape(column) + "</th>";
  html += "<th>report</th></tr></thead>\n<tbody>\n";
  for (size_t i = 0; i < t.cells.size(); ++i) {
    html += "<tr>";
    for (const std::string& cell : t.cells[i]) html += "<td>" + XmlEscape(cell) + "</td>";
    const std::string link = i < t.row_links.size() ? t.row_links[i] : "";
    html += link.empty() ? "<td></td>"
                         : "<td><a href=\"" + Href(link) + "\">" + XmlEscape(link) + "</a></td>";
    html += "</tr>\n";
  }
  html += "</tbody></table></div>\n<script>\n" + std::string(TableScript()) +
          "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace hbal
