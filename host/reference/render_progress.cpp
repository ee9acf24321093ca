#include "render_progress.h"

#include <utility>

namespace shclip::host {
namespace {

std::string format_seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", seconds);
  return text;
}

}  // namespace

std::string format_render_progress(const std::string& label, int done, int total, double elapsed_seconds) {
  const double fraction = total > 0 ? static_cast<double>(done) / total : 1.0;
  char head[96];
  std::snprintf(head, sizeof head, ": %.1f%% (%d/%d rows), ", 100.0 * fraction, done, total);
  std::string line = label + head + format_seconds(elapsed_seconds) + " elapsed, ETA ";
  if (done <= 0) return line + "?";
  return line + format_seconds(elapsed_seconds * static_cast<double>(total - done) / done);
}

RenderProgressPrinter::RenderProgressPrinter(std::FILE* stream, std::string label, double min_interval_seconds)
    : stream_(stream),
      label_(std::move(label)),
      min_interval_seconds_(min_interval_seconds),
      start_(std::chrono::steady_clock::now()) {}

void RenderProgressPrinter::operator()(int done, int total) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const bool last = done >= total;
  if (!last && last_print_seconds_ >= 0.0 && elapsed - last_print_seconds_ < min_interval_seconds_) return;
  last_print_seconds_ = elapsed;
  std::fprintf(stream_, "\r%s%s", format_render_progress(label_, done, total, elapsed).c_str(), last ? "\n" : "");
  std::fflush(stream_);
}

}  // namespace shclip::host
