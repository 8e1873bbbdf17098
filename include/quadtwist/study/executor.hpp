// quadtwist — the one executor of the experiment layer: compare, campaigns, tuning and the
// Python module run their independent simulations through it.
//
// `jobs` means one thing everywhere: the number of worker threads, 0 = all cores (oneTBB's
// default concurrency). Every task writes only its own slot of a result, so results do not
// depend on `jobs` or on the order in which tasks finish.
#pragma once

#include <cstddef>
#include <functional>

namespace quadtwist::study {

/// The threads `jobs` stands for: `jobs` when positive, else every core.
[[nodiscard]] int thread_count(int jobs);

/// Runs `task(i)` for every i in [0, n) on up to thread_count(jobs) threads and returns when
/// all have ended; the first exception a task throws is rethrown (the tasks not yet started
/// are skipped).
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& task);

}  // namespace quadtwist::study
