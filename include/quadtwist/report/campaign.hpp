// quadtwist — the files of a campaign (docs/campaigns.md#outputs): flights.csv, summary.json,
// report.md, worst/ (resolved scenario files that `quadtwist run` re-runs to the same
// numbers), envelope.csv with sweeps, and the figures (metric CDFs, success and RMSE against
// each varied key, box plots, envelope curves), all from the records sorted by (sweep point,
// flight, controller) as study::run_campaign_in_memory returns them.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"

namespace quadtwist::report {

/// Writes the campaign's files into `dir` (created); the figures when `plots`. A missing
/// gnuplot or a figure without data is one line on `log` (when not null), never an error.
void write_campaign_outputs(const std::filesystem::path& dir, const campaign::Campaign& c,
                            const std::vector<campaign::FlightRecord>& records, bool plots,
                            std::ostream* log);

}  // namespace quadtwist::report
