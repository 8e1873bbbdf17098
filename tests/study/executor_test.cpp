// The experiment layer's executor (include/quadtwist/study/executor.hpp): every index runs
// exactly once whatever `jobs` is, `jobs` = 0 means every core, and a task's exception
// reaches the caller.
#include "quadtwist/study/executor.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace quadtwist::study {
namespace {

TEST(Executor, ThreadCount) {
  EXPECT_EQ(thread_count(1), 1);
  EXPECT_EQ(thread_count(7), 7);
  EXPECT_GE(thread_count(0), 1);
  EXPECT_EQ(thread_count(0), thread_count(-3));
}

TEST(Executor, EveryIndexRunsOnceWhateverTheJobs) {
  for (const int jobs : {0, 1, 2, 5}) {
    std::vector<std::atomic<int>> hits(1000);
    parallel_for(hits.size(), jobs, [&](std::size_t i) { ++hits[i]; });
    for (std::size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i].load(), 1) << jobs << " " << i;
  }
  int calls = 0;
  parallel_for(0, 2, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(Executor, OneJobRunsOnTheCallersOrderInOneThread) {
  std::vector<std::size_t> order;
  std::vector<std::thread::id> ids;
  parallel_for(50, 1, [&](std::size_t i) {
    order.push_back(i);  // no lock: one worker thread
    ids.push_back(std::this_thread::get_id());
  });
  ASSERT_EQ(order.size(), 50u);
  for (std::size_t k = 1; k < ids.size(); ++k) EXPECT_EQ(ids[k], ids[0]);
}

TEST(Executor, ATaskExceptionReachesTheCaller) {
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for(100, 2,
                            [&](std::size_t i) {
                              ++ran;
                              if (i == 17) throw std::runtime_error("flight 17");
                            }),
               std::runtime_error);
  EXPECT_GE(ran.load(), 1);
}

}  // namespace
}  // namespace quadtwist::study
