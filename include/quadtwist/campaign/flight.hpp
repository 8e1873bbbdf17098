// quadtwist — one flight of a campaign (docs/campaigns.md): fly flight i's drawn scenario with one
// controller and keep what the outputs need. The record is the line format of the
// append-only flights.partial.jsonl; what a flight returns has already been through that
// text, so a resumed campaign and an uninterrupted one hold the same numbers.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/sim/time_inputs.hpp"

namespace quadtwist::campaign {

/// One finished (flight, controller).
struct FlightRecord {
  std::int64_t flight = 0;
  int sweep = -1, sweep_index = -1;  ///< the sweep point, (−1, −1) without sweeps
  std::string controller;
  std::uint64_t seed = 0;
  std::vector<double> values;   ///< drawn values, in the order of drawn_columns
  bool ok = true;               ///< status ok (false: diverged)
  double diverged_at = 0.0;     ///< [s], when !ok
  std::string reason;           ///< why it diverged, when !ok
  std::vector<double> metrics;  ///< in the order of metric_names(); +∞ when diverged
  std::optional<std::vector<double>> lambda1_final, lambda1_max;  ///< 6 each, astsmc/stsmc
  /// Robustness of each of the campaign's requirements (Campaign::requirements order; −∞ when
  /// diverged, docs/requirements.md).
  std::vector<double> rho;
  bool success = false;        ///< status ok and every `success` metric ≤ its bound
  std::vector<bool> criteria;  ///< each named criterion (empty for a single criterion)
};

/// One JSON object on one line (non-finite metrics as null).
[[nodiscard]] std::string record_json(const FlightRecord& r);
/// Parses one line; false when it is not a whole record (a truncated last line).
[[nodiscard]] bool parse_record(const std::string& line, FlightRecord& r);

/// Flies flight `d` of `c` with `controller` (one of c.controllers): its scenario, the run
/// (no time series), the metrics of metric_names() and the success test. Pure: no I/O.
/// `inputs` (may be null): tables of the reference and disturbance shared with the other
/// flights (sim/time_inputs.hpp); the record is the same bits with or without.
[[nodiscard]] FlightRecord fly(const Campaign& c, const FlightDraw& d,
                               const std::string& controller, TimeInputsCache* inputs = nullptr);

/// fly() of each of `draws`, in order, with the flights that can share a lane group flown
/// together in SIMD lanes (batch/lanes.hpp, docs/performance.md#lanes): every record is the same
/// bits as fly() of its draw alone.
[[nodiscard]] std::vector<FlightRecord> fly_lanes(const Campaign& c,
                                                  std::span<const FlightDraw> draws,
                                                  const std::string& controller,
                                                  TimeInputsCache* inputs = nullptr);

}  // namespace quadtwist::campaign
