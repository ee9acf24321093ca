// Number formatting shared by the stability report's sections.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace shclip::testing {

// An error for a table cell: "inf", "0" or two significant digits ("1.2e-05").
inline std::string format_error(double error) {
  if (std::isinf(error)) return "inf";
  if (error == 0) return "0";
  char text[32];
  std::snprintf(text, sizeof text, "%.1e", error);
  return text;
}

}  // namespace shclip::testing
