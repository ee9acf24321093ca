#include "shading_method.h"

namespace shclip::host {

const char* shading_method_name(ShadingMethod method) {
  switch (method) {
    case ShadingMethod::sh: return "sh";
    case ShadingMethod::sh_legendre: return "sh-legendre";
    case ShadingMethod::ltc: return "ltc";
    case ShadingMethod::arvo: return "arvo";
    case ShadingMethod::mc: return "mc";
  }
  return "?";
}

std::optional<ShadingMethod> parse_shading_method(const std::string& name) {
  for (ShadingMethod method : {ShadingMethod::sh, ShadingMethod::sh_legendre, ShadingMethod::ltc, ShadingMethod::arvo,
                                 ShadingMethod::mc})
    if (name == shading_method_name(method)) return method;
  return std::nullopt;
}

bool shading_method_uses_order(ShadingMethod method) {
  return method == ShadingMethod::sh || method == ShadingMethod::sh_legendre;
}

}  // namespace shclip::host
