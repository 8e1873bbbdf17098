// The page: static HTML + CSS + one script (page_script.cpp) reading the JSON data block.
#include "page.hpp"

#include "quadtwist/html/markdown.hpp"

namespace quadtwist::html {

extern const char* const kPageScript;  // page_script.cpp

namespace {

constexpr const char* kStyle = R"css(
body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;margin:0 auto;max-width:1280px;padding:0 16px 48px;color:#222}
h1{font-size:1.5em;margin:16px 0 4px}h2{border-bottom:1px solid #ddd;padding-bottom:4px;margin-top:28px}
nav a{margin-right:12px}
.banner{background:#fff3cd;border:1px solid #e0c36c;padding:8px 12px;margin:12px 0;border-radius:4px}
.plot{width:100%;min-height:260px;margin:4px 0}
.plot3d{width:100%;height:560px}
.runs label{margin-right:14px;white-space:nowrap;font-size:.9em}
.hint{color:#666;font-size:.9em}
pre.cmd{background:#f5f5f5;border:1px solid #ddd;padding:6px 8px;white-space:pre-wrap;word-break:break-all;font-size:.85em;min-height:1.2em}
#qt-report table{border-collapse:collapse;margin:8px 0;font-size:.9em}
#qt-report th,#qt-report td{border:1px solid #ccc;padding:3px 8px;text-align:left}
#qt-report th{background:#f2f2f2}
#qt-report img{max-width:100%}
#qt-report pre{background:#f5f5f5;padding:8px;overflow-x:auto}
code{background:#f3f3f3;padding:0 3px;border-radius:3px}
)css";

/// JSON inside <script>: "</" would end the element early; "<\/" is the same JSON string.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size() + 16);
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += json[i];
    }
  }
  return out;
}

}  // namespace

std::string render_page(const PageData& page) {
  std::string h;
  h.reserve(page.data_json.size() + page.report_html.size() + 32768);
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<title>" + escape(page.title) + "</title>\n<style>" + std::string(kStyle) + "</style>\n";
  if (!page.library.empty()) h += "<script src=\"" + escape(page.library) + "\"></script>\n";
  h += "</head>\n<body>\n";
  h += "<h1>" + escape(page.title) + "</h1>\n";
  h += "<nav id=\"qt-nav\"></nav>\n<div id=\"qt-banner\"></div>\n";
  std::string report =
      "<section id=\"qt-report-section\"><h2 id=\"report\">Report</h2>\n<div id=\"qt-report\">\n";
  report += page.report_html;
  if (!page.nested_reports.empty()) {
    report += "<h3>Reports of the nested folders</h3>\n<ul>\n";
    for (const auto& r : page.nested_reports)
      report += "<li><a href=\"" + escape(r) + "\">" + escape(r) + "</a></li>\n";
    report += "</ul>\n";
  }
  report += "</div></section>\n";
  // The main job's page opens on its verdicts (the report), its runs' plots after them
  // (docs/report-html.md#what-the-page-shows); every other page opens on its plots.
  if (page.kind == "reproduce") {
    h += report + "<div id=\"qt-plots\"></div>\n";
  } else {
    h += "<div id=\"qt-plots\"></div>\n" + report;
  }
  h += "<script type=\"application/json\" id=\"qt-data\">" + script_safe(page.data_json) +
       "</script>\n";
  h += "<script>\n" + std::string(kPageScript) + "\n</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace quadtwist::html
