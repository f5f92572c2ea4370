// eval::run_ordered: work on several threads, results taken in input order.

#include "mdesc/eval/jobs.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace mdesc::eval {
namespace {

struct Outcome {
  std::vector<std::size_t> results, emitted, progress;
};

/// Items that take longer the earlier they are, so that with several threads later ones
/// finish first.
Outcome run(std::size_t count, unsigned jobs) {
  Outcome o;
  o.results.assign(count, 0);
  run_ordered(
      count, jobs,
      [&](std::size_t i) {
        std::this_thread::sleep_for(std::chrono::microseconds(50 * (count - i)));
        o.results[i] = i * i + 1;
      },
      [&](std::size_t i) {
        EXPECT_EQ(o.results[i], i * i + 1) << "emitted before it finished";
        for (std::size_t k = 0; k < i; ++k) EXPECT_NE(o.results[k], 0u);
        o.emitted.push_back(i);
        return true;
      },
      [&](std::size_t done) { o.progress.push_back(done); });
  return o;
}

TEST(EvalJobs, ResultsAreEmittedInInputOrderForAnyNumberOfJobs) {
  const Outcome one = run(40, 1);
  std::vector<std::size_t> order(40);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  EXPECT_EQ(one.emitted, order);
  for (unsigned jobs : {2u, 4u, 64u}) {
    const Outcome many = run(40, jobs);
    EXPECT_EQ(many.emitted, order) << jobs;
    EXPECT_EQ(many.results, one.results) << jobs;
  }
}

TEST(EvalJobs, ProgressCountsFinishedItemsUpToAll) {
  const Outcome one = run(12, 1);
  std::vector<std::size_t> each(12);
  for (std::size_t i = 0; i < each.size(); ++i) each[i] = i + 1;
  EXPECT_EQ(one.progress, each) << "one job: one call per item";
  const Outcome many = run(12, 3);
  ASSERT_FALSE(many.progress.empty());
  EXPECT_EQ(many.progress.back(), 12u);
  for (std::size_t k = 1; k < many.progress.size(); ++k)
    EXPECT_GT(many.progress[k], many.progress[k - 1]);
}

TEST(EvalJobs, ResultsStreamOutWhileLaterItemsStillRun) {
  // Item 0 is emitted before item 3 has even started: emit() does not wait for the end.
  std::atomic<bool> started_last{false};
  bool emitted_first_early = false;
  run_ordered(
      4, 2,
      [&](std::size_t i) {
        if (i == 3) started_last = true;
        if (i >= 1) std::this_thread::sleep_for(std::chrono::milliseconds(80));
      },
      [&](std::size_t i) {
        if (i == 0) emitted_first_early = !started_last;
        return true;
      });
  EXPECT_TRUE(emitted_first_early);
}

TEST(EvalJobs, AFalseFromEmitStartsNoFurtherItem) {
  for (unsigned jobs : {1u, 3u}) {
    std::atomic<std::size_t> worked{0};
    std::vector<std::size_t> emitted;
    run_ordered(
        100, jobs,
        [&](std::size_t) {
          ++worked;
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        },
        [&](std::size_t i) {
          emitted.push_back(i);
          return i < 2;
        });
    EXPECT_EQ(emitted, (std::vector<std::size_t>{0, 1, 2})) << jobs;
    EXPECT_LT(worked.load(), 100u) << jobs;
    if (jobs == 1) {
      EXPECT_EQ(worked.load(), 3u);
    }
  }
}

TEST(EvalJobs, NoItemsOrNoCallbacksAreFine) {
  run_ordered(0, 4, [](std::size_t) { FAIL(); });
  std::atomic<std::size_t> worked{0};
  run_ordered(5, 4, [&](std::size_t) { ++worked; });
  EXPECT_EQ(worked.load(), 5u);
}

}  // namespace
}  // namespace mdesc::eval
