// quadtwist — the experiment layer's executor on oneTBB (study/executor.hpp).
#include "quadtwist/study/executor.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace quadtwist::study {

int thread_count(int jobs) { return jobs > 0 ? jobs : tbb::this_task_arena::max_concurrency(); }

void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& task) {
  if (n == 0) return;
  tbb::task_arena arena(thread_count(jobs));
  arena.execute([&] {
    // One task per index: simulations are long and of uneven length.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) task(i);
                      });
  });
}

}  // namespace quadtwist::study
