// The shading methods of the deferred renderer and their command-line names.
//
//   sh           the light polygon projected onto SH by the zonal-harmonic-factorisation integrator
//                (Belcour et al. 2018), times the BRDF's SH table (host/brdf_sh)
//   sh-legendre  the same with the Legendre-recurrence integrator (Wang & Ramamoorthi 2018)
//   ltc          linearly transformed cosines (Heitz et al. 2016), the project's fitted table
//   arvo         Lambert by the form factor + a normalised Phong lobe by Arvo 1995 (a different
//                BRDF from the GGX of the other methods and of the reference)
//   mc           progressive Monte Carlo: light and BRDF sampling combined with MIS
//                (host/monte_carlo), the running mean over frames converging to the reference
#pragma once

#include <optional>
#include <string>

namespace shclip::host {

enum class ShadingMethod { sh, sh_legendre, ltc, arvo, mc };

// "sh", "sh-legendre", "ltc", "arvo", "mc".
const char* shading_method_name(ShadingMethod method);
// The method of a name above, or nothing.
std::optional<ShadingMethod> parse_shading_method(const std::string& name);
// Whether the method's result depends on the SH order.
bool shading_method_uses_order(ShadingMethod method);

}  // namespace shclip::host
