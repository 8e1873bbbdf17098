// quadtwist compare — every controller on the identical scenario (issue: baselines).
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "quadtwist/html/report.hpp"
#include "quadtwist/io/results.hpp"
#include "quadtwist/report/figures.hpp"

namespace quadtwist::app {

namespace fs = std::filesystem;

std::string read_text_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void run_with_progress(std::vector<RunRecord>& runs, bool timeseries, int jobs) {
  study::RunOptions o;
  o.timeseries = timeseries;
  run_with_progress(runs, o, jobs);
}

void run_with_progress(std::vector<RunRecord>& runs, const study::RunOptions& options, int jobs) {
  study::run_all(runs, options, jobs, [&](const RunRecord& r, std::size_t n) {
    std::cerr << fmt::format("  [{}/{}] {:<28} {}\n", n, runs.size(), r.label,
                             r.result.status == RunStatus::kOk
                                 ? std::string("ok")
                                 : fmt::format("diverged at t = {:.3f} s", r.result.diverged_at));
  });
}

std::uintmax_t drop_figure_extras(const std::vector<fs::path>& dirs) {
  std::uintmax_t saved = 0;
  for (const fs::path& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d / "figures", ec)) continue;
    std::vector<fs::path> doomed;
    for (const auto& e : fs::directory_iterator(d / "figures", ec)) {
      const std::string name = e.path().filename().string();
      const bool svg = e.path().extension() == ".svg";
      const bool data =
          (e.path().extension() == ".csv" &&
           (name.find("_data") != std::string::npos || name.starts_with("plot_data"))) ||
          e.path().extension() == ".dat";
      if (svg || data) doomed.push_back(e.path());
    }
    for (const fs::path& p : doomed) {
      saved += fs::file_size(p, ec);
      fs::remove(p, ec);
    }
  }
  return saved;
}

std::vector<std::string> plot_comparison_safe(const fs::path& dir, const std::string& prefix,
                                              const std::string& title,
                                              const std::vector<RunRecord>& runs,
                                              const PlotOptions& options) {
  return report::comparison_figures(dir, prefix, title, runs, &std::cerr, options);
}

bool plot_runs_parallel(const std::vector<const RunRecord*>& runs, int jobs,
                        const PlotOptions& options) {
  return report::run_figures_parallel(runs, jobs, &std::cerr, options);
}

bool plot_runs_parallel(const std::vector<RunRecord>& runs, int jobs, const PlotOptions& options) {
  std::vector<const RunRecord*> p;
  for (const RunRecord& r : runs) p.push_back(&r);
  return plot_runs_parallel(p, jobs, options);
}

html::ReportResult write_html_safe(const fs::path& dir, bool no_html) {
  if (no_html) return {};
  try {
    return html::write_report(dir, &std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "warning: no report.html in " << dir.string() << ": " << e.what() << "\n";
    return {};
  }
}

void print_html_line(const html::ReportResult& page) {
  if (page.html.empty()) return;
  fmt::print("  report.html     {} ({})\n", page.html.string(),
             page.plotting ? "open it in a browser" : "no plots: the plotting library is missing");
}

bool plot_run_safe(const fs::path& dir) { return report::run_figures(dir, &std::cerr); }

bool plot_run_safe(const fs::path& dir, const Scenario& sc, const SeriesColumns& series) {
  return report::run_figures(dir, sc, series, &std::cerr);
}

int cmd_compare(const CompareArgs& a) {
  const LoadedScenario base = load_scenario(a.scenario, a.sets);
  const fs::path out =
      a.out.empty() ? fs::path("results") / ("compare-" + base.name) : fs::path(a.out);
  std::vector<RunRecord> runs = study::comparison_runs(base, a.controllers, out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw InputError("--out " + out.string(), "", "cannot create the directory");
  }
  std::cerr << fmt::format("compare: {} controllers on {}\n", runs.size(), base.name);
  const bool figures = !a.no_plots && !a.no_timeseries;
  study::RunOptions options;
  options.timeseries = !a.no_timeseries;
  options.keep_series = figures;  // the figures are drawn from memory
  run_with_progress(runs, options, a.jobs);
  const std::string title = fmt::format("{}: controller comparison", base.name);
  write_comparison(out, title, runs);
  if (figures) {
    std::cerr << "compare: drawing figures\n";
    plot_runs_parallel(runs, a.jobs);
    plot_comparison_safe(out, "compare", title, runs);
    for (RunRecord& r : runs) r.series.reset();
  }
  fmt::print("{}", read_text_file(out / "comparison.md"));
  fmt::print(
      "\nwrote {}/{{comparison.csv, comparison.json, comparison.md{}}} and one folder per "
      "controller\n",
      out.string(), a.no_plots || a.no_timeseries ? "" : ", figures/");
  print_html_line(write_html_safe(out, a.no_html));
  return kExitOk;
}

}  // namespace quadtwist::app
