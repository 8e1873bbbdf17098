// quadtwist — the comparison table of several runs: DIR/comparison.csv, .json and .md
// (docs/metrics.md#outputs-of-a-run lists the columns).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "quadtwist/study/compare.hpp"

namespace quadtwist::report {

/// Writes DIR/comparison.{csv,json,md}, one row per run in the order given.
void write_comparison(const std::filesystem::path& dir, const std::string& title,
                      const std::vector<study::RunRecord>& runs);

}  // namespace quadtwist::report
