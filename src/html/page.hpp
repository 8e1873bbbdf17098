// The HTML page of report.html: layout, style and the script that draws the embedded data
// with plotly.js (docs/report-html.md).
#pragma once

#include <string>
#include <vector>

namespace quadtwist::html {

struct PageData {
  std::string kind, title;
  std::string library;                      ///< path of plotly.min.js relative to the page
  std::string data_json;                    ///< runs, campaigns, history (report.cpp)
  std::string report_html;                  ///< the Markdown report, rendered
  std::vector<std::string> nested_reports;  ///< relative paths of nested report.md files
};

std::string render_page(const PageData& page);

}  // namespace quadtwist::html
