// A ray o + t d with its valid parameter range (t_min, t_max].
#pragma once

#include <limits>

#include <glm/vec3.hpp>

namespace shclip::host {

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // need not be unit; t is in units of |direction|
  double t_min = 0.0;
  double t_max = std::numeric_limits<double>::infinity();
};

}  // namespace shclip::host
