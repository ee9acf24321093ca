// Tests of the row scheduler: every row once, progress in order, exceptions passed on.
#include "parallel_rows.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace shclip::host {
namespace {

TEST(ParallelRows, ShadesEveryRowOnceAndReportsARisingCount) {
  for (const int threads : {1, 2, 3, 0}) {
    std::vector<std::atomic<int>> visits(37);
    std::vector<int> reported;
    for_each_row_in_parallel(
        37, threads, [&](int row) { ++visits[static_cast<std::size_t>(row)]; },
        [&](int done, int total) {
          EXPECT_EQ(total, 37);
          reported.push_back(done);
        });
    for (const std::atomic<int>& count : visits) EXPECT_EQ(count.load(), 1) << threads << " threads";
    ASSERT_EQ(reported.size(), 37u);
    for (int i = 0; i < 37; ++i) EXPECT_EQ(reported[static_cast<std::size_t>(i)], i + 1);
  }
  for_each_row_in_parallel(0, 2, [](int) { FAIL() << "no rows to shade"; }, {});
}

TEST(ParallelRows, RethrowsTheFirstFailureAndStopsHandingOutRows) {
  // One thread: rows 0..3, then the failure stops it.
  std::atomic<int> shaded{0};
  EXPECT_THROW(for_each_row_in_parallel(
                   1000, 1,
                   [&](int row) {
                     ++shaded;
                     if (row == 3) throw std::runtime_error("row 3");
                   },
                   {}),
               std::runtime_error);
  EXPECT_EQ(shaded.load(), 4);
  // Two threads: the other one stops handing out rows soon after the failure. Every other row
  // takes 1 ms, so shading them all would take ~1 s; a trivial row let a thread race through all
  // 996 while the failing one was descheduled on a loaded machine (seen once in CI-like runs).
  shaded = 0;
  EXPECT_THROW(for_each_row_in_parallel(
                   1000, 2,
                   [&](int row) {
                     ++shaded;
                     if (row == 3) throw std::runtime_error("row 3");
                     std::this_thread::sleep_for(std::chrono::milliseconds(1));
                   },
                   {}),
               std::runtime_error);
  EXPECT_LT(shaded.load(), 1000);
}

}  // namespace
}  // namespace shclip::host
