// quadtwist — what the campaign writers share (src/report/campaign*.cpp, envelope.cpp).
#pragma once

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "quadtwist/campaign/campaign.hpp"
#include "quadtwist/campaign/flight.hpp"
#include "quadtwist/metrics/named.hpp"

namespace quadtwist::report::detail {

inline constexpr int kBins = 5;

inline std::size_t metric_index(const std::string& name) {
  const auto& n = metric_names();
  return static_cast<std::size_t>(std::find(n.begin(), n.end(), name) - n.begin());
}

/// A drawn column of the records.
struct Column {
  std::string name;
  std::size_t index;  // into FlightRecord::values
};

/// Equal-count bins of a drawn column (edges from the sorted values).
inline std::vector<double> bin_edges(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> e;
  for (int b = 0; b <= kBins; ++b) e.push_back(campaign::percentile_sorted(v, b / double(kBins)));
  return e;
}

inline int bin_of(double x, const std::vector<double>& e) {
  for (int b = 0; b < kBins - 1; ++b) {
    if (x < e[static_cast<std::size_t>(b + 1)]) return b;
  }
  return kBins - 1;
}

/// The campaign figures (CDF, box plot, scatter and success per drawn column) into
/// dir/figures; returns the stems drawn (empty when gnuplot is missing).
std::vector<std::string> draw_campaign_figures(const std::filesystem::path& dir,
                                               const campaign::Campaign& c,
                                               const std::vector<campaign::FlightRecord>& recs,
                                               const std::vector<Column>& cols, std::ostream* log);

}  // namespace quadtwist::report::detail
