// quadtwist — every search of a falsification on oneTBB threads (falsify/falsify.hpp): the
// (controller, run) pairs in parallel, and a design's points in parallel inside a pair. Each
// task writes its own slot, so the records do not depend on the thread count.
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <mutex>

#include "quadtwist/falsify/falsify.hpp"
#include "quadtwist/study/executor.hpp"

namespace quadtwist::falsify {

std::vector<RunRecord> run_all(const Problem& p, int jobs, std::vector<RunRecord> done,
                               const std::function<void(const RunRecord&)>& on_run,
                               const std::function<void()>& on_eval) {
  const auto runs = static_cast<std::size_t>(p.runs);
  const std::size_t n = p.controllers.size() * runs;
  std::vector<RunRecord> out(n);
  std::vector<bool> have(n, false);
  for (RunRecord& r : done) {
    const std::size_t i = r.controller * runs + static_cast<std::size_t>(r.run - 1);
    if (r.controller < p.controllers.size() && r.run >= 1 && r.run <= p.runs) {
      out[i] = std::move(r);
      have[i] = true;
    }
  }
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i) {
    if (!have[i]) todo.push_back(i);
  }
  std::mutex lock;
  // A design's points: in parallel, isolated so that a waiting thread never takes up another
  // pair (whose NLopt search would then run inside this one's).
  const Parallel parallel = [](std::size_t m, const std::function<void(std::size_t)>& task) {
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 1),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) task(i);
                        });
    });
  };
  const std::function<void(std::size_t)> tick = [&](std::size_t) {
    if (on_eval) on_eval();
  };
  tbb::task_arena arena(study::thread_count(jobs));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, todo.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t k = r.begin(); k != r.end(); ++k) {
                          const std::size_t i = todo[k];
                          RunRecord rec = search(
                              p, i / runs, static_cast<std::int64_t>(i % runs) + 1, parallel, tick);
                          {
                            const std::lock_guard<std::mutex> g(lock);
                            if (on_run) on_run(rec);
                          }
                          out[i] = std::move(rec);
                        }
                      });
  });
  return out;
}

}  // namespace quadtwist::falsify
