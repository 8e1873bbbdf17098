// quadtwist — what the tuning writers share (src/report/tuning.cpp, tuned_comparison.cpp).
#pragma once

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "quadtwist/study/stats.hpp"
#include "quadtwist/tune/tune.hpp"

namespace quadtwist::report::detail {

using tjson = nlohmann::ordered_json;

inline tjson nn(double v) { return std::isfinite(v) ? tjson(v) : tjson(nullptr); }

/// The objective as Markdown: `m0` + w1·`m1` …
[[nodiscard]] std::string objective_text(const tune::Tuning& t);
/// A set's statistics in summary.json.
[[nodiscard]] tjson stats_json(const study::FlightStats& s);
/// A row of the before/after table (kStatsHeader's columns).
[[nodiscard]] std::string stats_row(const std::string& a, const std::string& b,
                                    const study::FlightStats& s);
extern const char* const kStatsHeader;

/// The whole content of a text file ("" if unreadable).
[[nodiscard]] std::string read_text(const std::filesystem::path& p);

}  // namespace quadtwist::report::detail
