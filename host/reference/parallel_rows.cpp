#include "parallel_rows.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace shclip::host {

void for_each_row_in_parallel(int rows, int thread_count, const std::function<void(int)>& shade_row,
                              const std::function<void(int, int)>& progress) {
  if (thread_count <= 0) thread_count = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  thread_count = std::max(1, std::min(thread_count, rows));
  std::atomic<int> next{0};
  std::mutex report_mutex;
  int finished = 0;
  std::exception_ptr first_failure;
  const auto work = [&] {
    try {
      while (true) {
        const int row = next.fetch_add(1);
        if (row >= rows) return;
        shade_row(row);
        const std::lock_guard lock(report_mutex);
        if (progress) progress(++finished, rows);
      }
    } catch (...) {
      const std::lock_guard lock(report_mutex);
      if (!first_failure) first_failure = std::current_exception();
      next = rows;
    }
  };
  std::vector<std::thread> helpers;
  for (int i = 1; i < thread_count; ++i) helpers.emplace_back(work);
  work();
  for (std::thread& helper : helpers) helper.join();
  if (first_failure) std::rethrow_exception(first_failure);
}

}  // namespace shclip::host
