// report.html: one interactive page for an output folder of `run`, `compare`, `campaign`,
// `tune` or `reproduce` (docs/report-html.md). The page opens from the file system with no
// server and no network; the plotting library (plotly.js, installed by scripts/setup.sh from
// package-lock.json) is copied once into DIR/assets/.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

namespace quadtwist::html {

struct ReportResult {
  std::filesystem::path html;  ///< DIR/report.html
  std::string kind;            ///< run | compare | campaign | tune | reproduce
  bool plotting = false;       ///< the plotting library was found and copied into assets/
  std::size_t bytes = 0;       ///< size of report.html
};

/// Where the plotting library is looked up: $QUADTWIST_ASSETS if set (only there), else
/// assets/ next to the executable (the build tree), ../share/quadtwist/assets (an install),
/// then the build and install directories this library was configured with. Empty if none.
std::filesystem::path find_assets();

/// (Re)writes DIR/report.html from the files DIR holds (timeseries.csv, summary.json,
/// report.md, comparison.*, flights.csv, envelope.csv, history.csv and the per-run
/// subfolders) and copies the plotting library into DIR/assets/. Throws
/// quadtwist::InputError (one line naming the folder and the reason) when DIR is not a
/// quadtwist output folder. Without the plotting library the page keeps the report's text
/// and tables; `warn` (if not null) then gets one line, once per process.
ReportResult write_report(const std::filesystem::path& dir, std::ostream* warn = nullptr);

}  // namespace quadtwist::html
