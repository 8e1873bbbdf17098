// quadtwist CLI — `reproduce`, the realistic-world section (report.md section 7).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"

namespace quadtwist::app {

struct RealisticSection {
  std::string markdown;              ///< the report section
  std::vector<std::string> console;  ///< one plain line per controller for the console
};

/// Runs every controller on paper-wind and paper-realistic, plus the one-layer ablations,
/// and writes the section (figures under out/figures and the runs' own folders).
[[nodiscard]] RealisticSection realistic_section(const ReproduceArgs& a,
                                                 const std::filesystem::path& out);

/// Claim 6 of the report: robustness, tested by a campaign of paper-realistic.
struct ClaimSix {
  std::string markdown;
  std::string verdict;            ///< for the paper's law: holds | does not hold | inconclusive
  std::string dead_band_verdict;  ///< the same criterion for the dead-band fix
};
[[nodiscard]] ClaimSix claim_six(const ReproduceArgs& a, const std::filesystem::path& out);

}  // namespace quadtwist::app
