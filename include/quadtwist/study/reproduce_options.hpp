// quadtwist — what `reproduce` is asked to do (README.md, docs/architecture.md): the options every
// section of the paper's reproduction reads. The CLI fills it from its flags; the sections live in
// study/ (the runs and the verdicts, as data) and report/ (the Markdown of report.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace quadtwist::study {

/// One progress line for the user (the CLI prints it on stderr); never null in a section.
using LogFn = std::function<void(const std::string& line)>;

struct ReproduceOptions {
  std::vector<std::string> sets;  ///< `--set KEY=VALUE` overrides applied to every run
  std::filesystem::path out = "results/reproduce";
  bool plots = true;  ///< draw the figures (`--no-plots` turns them off)
  int jobs = 0;       ///< worker threads, 0 = all cores (study/executor.hpp)
  /// Each run's timeseries.csv keeps every n-th row (1 = all).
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

}  // namespace quadtwist::study
