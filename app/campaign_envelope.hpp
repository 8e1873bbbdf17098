// quadtwist CLI — the robustness envelope of a campaign with `sweep` (docs/campaigns.md#envelopes).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign.hpp"

namespace quadtwist::app {

/// One controller's curve along one sweep under one criterion (0: the first or only one).
struct EnvelopeCurve {
  std::size_t sweep = 0, criterion = 0;
  std::string controller;
  std::vector<std::int64_t> flights, successes, diverged;  ///< per grid value
  std::vector<double> rate, low, high, rmse_median, rmse_p95, u2_median;
  campaign::Margins m;
};
struct Envelope {
  std::vector<EnvelopeCurve> curves;  ///< by sweep, criterion, controller
};

[[nodiscard]] Envelope envelope(const campaign::Campaign& c, const std::vector<FlightRecord>& recs);
[[nodiscard]] std::string envelope_csv(const campaign::Campaign& c, const Envelope& e);
[[nodiscard]] nlohmann::json envelope_json(const campaign::Campaign& c, const Envelope& e);
/// Per named criterion and controller: flights, successes, rate, Wilson interval.
[[nodiscard]] nlohmann::json criteria_json(const campaign::Campaign& c,
                                           const std::vector<FlightRecord>& recs);
[[nodiscard]] std::string margin_table(const campaign::Campaign& c, const Envelope& e);
/// envelope_success_S and envelope_rmse_S in DIR/figures (after the campaign's own figures).
std::vector<std::string> draw_envelope_figures(const std::filesystem::path& dir,
                                               const campaign::Campaign& c, const Envelope& e);

}  // namespace quadtwist::app
