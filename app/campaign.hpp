// quadtwist CLI — `campaign`: Monte Carlo campaigns on threads and MPI ranks (SPEC §15).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"

namespace quadtwist::app {

/// One finished (flight, controller): everything the final outputs need, as it is stored in
/// the append-only record flights.partial.jsonl (one JSON object per line).
struct FlightRecord {
  std::int64_t flight = 0;
  std::string controller;
  std::uint64_t seed = 0;
  std::vector<double> values;  ///< drawn values, in the order of drawn_columns
  bool ok = true;
  double diverged_at = 0.0;
  std::string reason;
  std::vector<double> metrics;  ///< in the order of metric_names(); +∞ when diverged
  std::optional<std::vector<double>> lambda1_final, lambda1_max;  ///< 6 each, astsmc/stsmc
  bool success = false;
};

[[nodiscard]] std::string record_json(const FlightRecord& r);
/// Parses one line; false when it is not a whole record (a truncated last line).
[[nodiscard]] bool parse_record(const std::string& line, FlightRecord& r);

struct CampaignArgs {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  int jobs = 0;
  bool resume = false, quiet = false, no_plots = false;
};
int cmd_campaign(const CampaignArgs& a);

/// Runs a campaign without files (for `reproduce`): every record, sorted by flight then
/// controller. Progress on stderr unless `quiet`.
[[nodiscard]] std::vector<FlightRecord> run_campaign_in_memory(const campaign::Campaign& c,
                                                               int jobs, bool quiet);

/// Writes flights.csv, summary.json, report.md, worst/ and figures/ for sorted records.
void write_campaign_outputs(const std::filesystem::path& dir, const campaign::Campaign& c,
                            const std::vector<FlightRecord>& records, bool plots);

/// Per controller, what the report says: success count and Wilson interval, and the
/// steady-RMSE percentiles over non-diverged flights.
struct ControllerStats {
  std::string controller;
  std::int64_t flights = 0, successes = 0, divergences = 0;
  campaign::Interval wilson;
  double rmse_median = 0, rmse_p95 = 0, rmse_max = 0, rmse_mean = 0;
};
[[nodiscard]] std::vector<ControllerStats> controller_stats(const campaign::Campaign& c,
                                                            const std::vector<FlightRecord>& r);

}  // namespace quadtwist::app
