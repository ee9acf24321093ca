// Progress lines for long renders: percent done, elapsed time and an estimate of the time left.
//
//   reference: 42.2% (76/180 rows), 12.3 s elapsed, ETA 16.8 s
//
// The estimate assumes the remaining rows cost what the finished ones did on average (rows are
// handed out in order, so early rows are not systematically cheaper; a scene whose costly region
// sits at the bottom of the image makes the early estimate optimistic).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace shclip::host {

// One progress line (without a line ending) for `done` of `total` units after elapsed_seconds.
// Before the first unit is done the ETA is unknown and shown as "ETA ?".
std::string format_render_progress(const std::string& label, int done, int total, double elapsed_seconds);

// A callable for GBufferOptions::progress or ReferenceRenderOptions::progress: rewrites one
// line on `stream` (carriage return, no newline) at most every min_interval_seconds and always at
// the last unit, which ends the line. The clock starts at construction.
class RenderProgressPrinter {
 public:
  RenderProgressPrinter(std::FILE* stream, std::string label, double min_interval_seconds = 0.5);
  void operator()(int done, int total);

 private:
  std::FILE* stream_;
  std::string label_;
  double min_interval_seconds_;
  std::chrono::steady_clock::time_point start_;
  double last_print_seconds_ = -1.0;
};

}  // namespace shclip::host
