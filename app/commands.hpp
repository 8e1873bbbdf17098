// quadtwist CLI — the commands, and what they share.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "quadtwist/html/report.hpp"
#include "quadtwist/io/scenario_io.hpp"
#include "quadtwist/metrics/windows.hpp"
#include "quadtwist/plot/plot.hpp"
#include "quadtwist/report/comparison.hpp"
#include "quadtwist/sim/simulator.hpp"
#include "quadtwist/study/compare.hpp"
#include "quadtwist/study/reproduce_options.hpp"

namespace quadtwist::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitDiverged = 3;

/// The whole content of a text file ("" if unreadable).
std::string read_text_file(const std::filesystem::path& p);

using report::write_comparison;
using study::RunRecord;
using study::steady_rmse_norm;

/// study::run_all with one progress line per finished run on stderr.
void run_with_progress(std::vector<RunRecord>& runs, bool timeseries, int jobs);
void run_with_progress(std::vector<RunRecord>& runs, const study::RunOptions& options, int jobs);

/// Draws the comparison figures; a missing gnuplot is one warning line. Returns the
/// figure stems written (without extension), empty when none.
std::vector<std::string> plot_comparison_safe(const std::filesystem::path& dir,
                                              const std::string& prefix, const std::string& title,
                                              const std::vector<RunRecord>& runs,
                                              const PlotOptions& options = {});

/// Draws a run's figures; a missing gnuplot is one warning line. True when drawn.
bool plot_run_safe(const std::filesystem::path& dir);
/// The same from memory: the run's logged rows and the scenario it flew.
bool plot_run_safe(const std::filesystem::path& dir, const Scenario& sc,
                   const SeriesColumns& series);

/// Writes dir/report.html (docs/report-html.md) unless `no_html`; a failure, or the plotting
/// library missing (said once per process), is one warning line on stderr, never a lost
/// result.
/// Returns the page written (empty `html` when none).
html::ReportResult write_html_safe(const std::filesystem::path& dir, bool no_html);

/// Prints the console line naming the page (as for the figures) when one was written.
void print_html_line(const html::ReportResult& page);

/// Draws several runs' figures in parallel (each gnuplot is its own process). True when all drawn.
/// Runs that kept their series (study::RunOptions::keep_series) are drawn from memory.
bool plot_runs_parallel(const std::vector<RunRecord>& runs, int jobs,
                        const PlotOptions& options = {});
bool plot_runs_parallel(const std::vector<const RunRecord*>& runs, int jobs,
                        const PlotOptions& options = {});

/// The scenario (file, '-' or preset) with --set overrides and --controller NAME applied
/// (docs/scenario-reference.md); bad input throws InputError.
LoadedScenario load_with_controller(const std::string& spec, std::vector<std::string> sets,
                                    const std::string& controller);
/// quadtwist run (app/run.cpp): exit 0, or 3 when the flight diverged.
int cmd_run(const std::string& spec, const std::vector<std::string>& sets,
            const std::string& controller, std::string out_dir, bool no_timeseries, bool no_plots,
            bool no_html);
/// quadtwist export crazyflie (app/export.cpp): writes the Crazyflie app into out_dir.
int cmd_export_crazyflie(const std::string& spec, const std::vector<std::string>& sets,
                         const std::string& controller, const std::string& out_dir);
/// quadtwist check (app/check.cpp): exit 0, or 1 when a condition fails.
int cmd_check(const std::string& spec, const std::vector<std::string>& sets,
              const std::string& controller, const std::string& delta_text);

struct CompareArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::vector<std::string> controllers;
  std::string out;
  bool no_timeseries = false, no_plots = false;
  bool no_html = false;
  int jobs = 0;
};
int cmd_compare(const CompareArgs& a);

struct ReproduceArgs {
  std::vector<std::string> sets;
  std::string out;
  bool no_plots = false;
  bool no_html = false;
  int jobs = 0;
  /// Once the figures are drawn, each run's timeseries.csv keeps every n-th row (1 = all).
  int timeseries_every = 100;
  /// Keep full-rate series, SVG figures and the figures' data files.
  bool full = false;
  /// Flights per controller of the claim-6 campaign.
  std::int64_t flights = 200;
  /// Evaluations per controller of the "tuned against tuned" section (0 skips it).
  std::int64_t tune_budget = 20;
  /// Flights per sweep point of section 9, "which law survives" (0 skips it).
  std::int64_t survival_flights = 40;
  /// Flights per sweep point of section 9.2, "which law survives on a Crazyflie" (0 skips it).
  std::int64_t crazyflie_flights = 40;
  /// Evaluations per contender of section 10, "the worst world for each law" (0 skips it).
  std::int64_t falsify_budget = 30;
};

/// Removes the SVG figures and the figures' data files (`*_data*.csv`, `plot_data*.csv`,
/// `*.dat`)
/// under each `dir/figures`. Returns the bytes saved.
std::uintmax_t drop_figure_extras(const std::vector<std::filesystem::path>& dirs);
int cmd_reproduce(const ReproduceArgs& a);

/// The library's options of `reproduce` from the CLI's (out = "results/reproduce" when empty).
[[nodiscard]] study::ReproduceOptions reproduce_options(const ReproduceArgs& a);

}  // namespace quadtwist::app
