// GlRenderResult's medians (gl_deferred_renderer.h): shared by the OpenGL and Vulkan renderers and
// by both builds of the OpenGL one (with and without the scene effects), so not in
// gl_deferred_renderer.cpp.
#include <algorithm>
#include <vector>

#include "gl_deferred_renderer.h"

namespace shclip::host {
namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

template <typename Member>
double median_of(const std::vector<GlFrameTimes>& frames, Member member) {
  std::vector<double> values;
  for (const GlFrameTimes& frame : frames) values.push_back(frame.*member);
  return median(values);
}

}  // namespace

double GlRenderResult::median_frame_milliseconds() const {
  return median_of(frames, &GlFrameTimes::frame_milliseconds);
}
double GlRenderResult::median_lighting_milliseconds() const {
  return median_of(frames, &GlFrameTimes::lighting_milliseconds);
}
double GlRenderResult::median_wall_milliseconds() const {
  return median_of(frames, &GlFrameTimes::wall_milliseconds);
}

}  // namespace shclip::host
