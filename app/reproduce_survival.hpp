// quadtwist CLI — `reproduce`, section 9 "Which law survives"
// (docs/campaigns.md#which-law-survives): campaigns/envelope-laws.yaml in its small form, the tuned
// table at its base point, and the plain verdicts.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"

namespace quadtwist::app {

struct SurvivalSection {
  std::string markdown;                        ///< the report section
  std::vector<std::string> console;            ///< plain lines for the console
  std::vector<std::filesystem::path> folders;  ///< output folders (figure extras dropped)
};

/// Runs the study's small form into out/survival (flights.csv, envelope.csv, summary.json,
/// report.md, worst/, figures/) and, with a tuning budget, its tuned table into
/// out/survival/tuned; `a.survival_flights` = 0 skips the section.
[[nodiscard]] SurvivalSection survival_section(const ReproduceArgs& a,
                                               const std::filesystem::path& out);

}  // namespace quadtwist::app
