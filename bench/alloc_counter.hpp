// quadtwist benchmarks — a process-wide count of operator new calls (alloc_counter.cpp
// replaces the global allocation functions). Used to show that the sample step does not
// allocate: allocations per run do not grow with the duration, and the micro-benchmark
// loops allocate nothing.
#pragma once

#include <cstdint>

namespace quadtwist::bench {

/// Number of successful global operator new / new[] calls (every overload) so far.
[[nodiscard]] std::uint64_t allocation_count() noexcept;

}  // namespace quadtwist::bench
