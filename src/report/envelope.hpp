// quadtwist — the envelope's files, for the campaign writer (src/report/campaign.cpp).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/study/envelope.hpp"

namespace quadtwist::report {

/// envelope.csv: rows by sweep, value, criterion (with named criteria), controller.
[[nodiscard]] std::string envelope_csv(const campaign::Campaign& c, const study::Envelope& e);
/// summary.json's `envelope`.
[[nodiscard]] nlohmann::json envelope_json(const campaign::Campaign& c, const study::Envelope& e);
/// Per named criterion and controller: flights, successes, rate, Wilson interval.
[[nodiscard]] nlohmann::json criteria_json(const campaign::Campaign& c,
                                           const std::vector<campaign::FlightRecord>& recs);
/// The margin table at the top of report.md.
[[nodiscard]] std::string margin_table(const campaign::Campaign& c, const study::Envelope& e);
/// envelope_success_S and envelope_rmse_S in DIR/figures (after the campaign's own figures).
std::vector<std::string> draw_envelope_figures(const std::filesystem::path& dir,
                                               const campaign::Campaign& c,
                                               const study::Envelope& e);

}  // namespace quadtwist::report
