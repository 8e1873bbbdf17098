// quadtwist — a robustness in the project's files (docs/requirements.md#outputs): a JSON number,
// or the string "inf", "-inf" or "nan"; in CSV and Markdown the shortest round-trip text or the
// same three words. One writer and one reader for summary.json, flights.csv, campaign records,
// falsification files and their journals.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>
#include <string_view>

namespace quadtwist::requirements {

/// The shortest text that reads back to the same double, or `inf`, `-inf`, `nan`.
[[nodiscard]] inline std::string robustness_text(double rho) {
  if (std::isnan(rho)) return "nan";
  if (std::isinf(rho)) return rho > 0.0 ? "inf" : "-inf";
  return fmt::format("{}", rho);
}

/// A JSON value: the number, or one of the three words (Json: nlohmann::json or ordered_json).
template <class Json>
[[nodiscard]] Json robustness_json(double rho) {
  if (std::isfinite(rho)) return Json(rho);
  return Json(robustness_text(rho));
}

/// The robustness a JSON value holds (a number, "inf", "-inf"; anything else is NaN).
template <class Json>
[[nodiscard]] double robustness_from_json(const Json& j) {
  if (j.is_number()) return j.template get<double>();
  if (!j.is_string()) return std::numeric_limits<double>::quiet_NaN();
  const std::string s = j.template get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace quadtwist::requirements
