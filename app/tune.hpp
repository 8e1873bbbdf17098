// quadtwist CLI — `tune` (docs/tuning.md): the command's wiring (Ctrl-C, progress on stderr,
// the console lines) over the library's tuning driver (study/tuning.hpp) and writers
// (report/tuning.hpp), and the names `reproduce` reuses.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "commands.hpp"
#include "quadtwist/study/stats.hpp"
#include "quadtwist/study/tuning.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::app {

struct TuneArgs {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  std::vector<std::string> controllers;  ///< empty: the file's controller
  int jobs = 0;
  std::int64_t budget = 0;  ///< > 0: replaces tune.optimizer.max_evaluations
  bool quiet = false, no_plots = false;
  bool no_html = false;
};
int cmd_tune(const TuneArgs& a);

/// The tuning driver and its records (study/tuning.hpp); the files (report/tuning.hpp).
using study::campaign_variant;
using study::measure;
using study::records_objective;
using study::set_stats;
using study::SetComparison;
using study::TunedController;

/// Flights on `jobs` oneTBB threads (0 = all cores); tasks write their own slots.
[[nodiscard]] tune::Executor study_executor(int jobs);

/// Runs the optimization of one controller (progress on stderr unless quiet; `stop` ends it
/// early, keeping the record).
[[nodiscard]] TunedController run_tuning(const tune::Tuning& t, const tune::ControllerTuning& ct,
                                         int jobs, bool quiet, const std::atomic<bool>* stop);

/// report::write_tune_outputs with its warnings on stderr.
void write_tune_outputs(const std::filesystem::path& dir, const tune::Tuning& t,
                        const TunedController& tc, bool plots, int jobs);

/// report::write_tuned_comparison with its warnings on stderr.
void write_tuned_comparison(const std::filesystem::path& dir, const tune::Tuning& t,
                            const std::vector<TunedController>& tcs, bool plots, int jobs);

}  // namespace quadtwist::app
