// quadtwist — the one number formatter of the writers (campaign, tuning, envelope): finite
// numbers as the shortest text that reads back to the same double (fmt's `{}`), or with a
// fixed format in Markdown tables; a non-finite value is written one way per kind of file
// (docs/decisions.md#the-campaign-runner-and-the-tuning-driver-in-the-library-study-report):
//   CSV cell      empty
//   JSON          null (the writers' own json helpers)
//   gnuplot data  NaN  (the scripts say `set datafile missing 'NaN'`)
//   Markdown      the writer's mark: "—" in the campaign tables (no value: no flight that did
//                 not diverge), "∞" in the tuning tables (a diverged flight counts as +∞; a
//                 set without steady samples prints "∞" too, as it always has)
#pragma once

#include <string>
#include <string_view>

namespace quadtwist::report {

/// A CSV cell: shortest round trip, "" when not finite.
[[nodiscard]] std::string csv_number(double v);

/// A value in a gnuplot data file: shortest round trip, "NaN" when not finite.
[[nodiscard]] std::string data_number(double v);

/// A Markdown table number with a fmt format (default 4 significant digits); `non_finite`
/// when not finite.
[[nodiscard]] std::string table_number(double v, std::string_view non_finite,
                                       std::string_view format = "{:.4g}");

/// The non-finite marks of the campaign and the tuning tables.
inline constexpr std::string_view kNoValue = "—";
inline constexpr std::string_view kInfinite = "∞";

}  // namespace quadtwist::report
