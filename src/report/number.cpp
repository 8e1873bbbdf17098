// quadtwist — the writers' number formatter (report/number.hpp).
#include "quadtwist/report/number.hpp"

#include <fmt/format.h>

#include <cmath>

namespace quadtwist::report {

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

std::string data_number(double v) {
  return std::isfinite(v) ? fmt::format("{}", v) : std::string("NaN");
}

std::string table_number(double v, std::string_view non_finite, std::string_view format) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : std::string(non_finite);
}

}  // namespace quadtwist::report
