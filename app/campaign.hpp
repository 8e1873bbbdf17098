// quadtwist CLI — `campaign`: Monte Carlo campaigns on threads and MPI ranks (docs/campaigns.md),
// --resume and its signal handling, over the library's runner (study/campaign_run.hpp) and
// writers (report/campaign.hpp); and the names `reproduce` and `tune` reuse.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/study/stats.hpp"

namespace quadtwist::app {

/// One finished (flight, controller), and its line of flights.partial.jsonl (the library's
/// campaign/flight.hpp).
using campaign::FlightRecord;
using campaign::fly;
using campaign::parse_record;
using campaign::record_json;

struct CampaignArgs {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  int jobs = 0;
  bool resume = false, quiet = false, no_plots = false;
  bool no_html = false;
  bool no_lanes = false;  ///< every flight on its own (the files are the same)
};
int cmd_campaign(const CampaignArgs& a);

/// study::run_campaign_in_memory (for `reproduce`): every record, sorted by (sweep point,
/// flight, controller). Progress on stderr unless `quiet`.
[[nodiscard]] std::vector<FlightRecord> run_campaign_in_memory(const campaign::Campaign& c,
                                                               int jobs, bool quiet);

/// report::write_campaign_outputs with its warnings on stderr: flights.csv, summary.json,
/// report.md, worst/ and figures/ for sorted records.
void write_campaign_outputs(const std::filesystem::path& dir, const campaign::Campaign& c,
                            const std::vector<FlightRecord>& records, bool plots);

using study::controller_stats;

}  // namespace quadtwist::app
