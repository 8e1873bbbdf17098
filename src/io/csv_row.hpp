// quadtwist — the one formatter of a timeseries.csv line (docs/metrics.md#outputs-of-a-run),
// shared by the CSV writer (results.cpp) and the in-memory series (series.cpp), so a row
// formatted from memory is the line the writer wrote.
#pragma once

#include <fmt/compile.h>
#include <fmt/format.h>

#include <cstddef>

namespace quadtwist::detail {

/// Appends the `n` values of one row, comma separated, each in the shortest form that
/// round-trips exactly; a column whose `blank[i]` is set is an empty cell. No newline.
template <typename Blank>
inline void append_csv_values(fmt::memory_buffer& buf, const double* v, const Blank& blank,
                              std::size_t n) {
  // Each number is formatted into a small array through a plain pointer (fmt's fast path,
  // no per-character buffer checks) and appended at once: the same formatter and spec, so
  // the same text as formatting into the buffer directly.
  char tmp[48];  // ',' and the longest shortest-round-trip double (24 characters)
  for (std::size_t i = 0; i < n; ++i) {
    char* at = tmp;
    if (i) *at++ = ',';
    if (!blank[i]) at = fmt::format_to(at, FMT_COMPILE("{}"), v[i]);  // shortest round-trip
    buf.append(tmp, at);
  }
}

}  // namespace quadtwist::detail
