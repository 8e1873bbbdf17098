// quadtwist — the figures of runs and comparisons for the writers of the experiment layer
// (docs/figures.md), drawn by io/plot.hpp through the one gnuplot driver (plot/gnuplot.hpp).
// A missing or failing gnuplot is never a lost result: one warning line on `log` (when not
// null) and no figure.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "quadtwist/study/compare.hpp"

namespace quadtwist::report {

/// Draws a run folder's figures (figures/ beside its timeseries.csv). True when drawn.
bool run_figures(const std::filesystem::path& dir, std::ostream* log);

/// Draws several runs' figures in parallel on up to `jobs` threads (each gnuplot is its own
/// process). True when all were drawn.
bool run_figures_parallel(const std::vector<const study::RunRecord*>& runs, int jobs,
                          std::ostream* log);

/// Draws the comparison figures of `runs` into dir/figures/PREFIX_*; returns the figure stems
/// written (without extension), empty when none.
std::vector<std::string> comparison_figures(const std::filesystem::path& dir,
                                            const std::string& prefix, const std::string& title,
                                            const std::vector<study::RunRecord>& runs,
                                            std::ostream* log);

}  // namespace quadtwist::report
