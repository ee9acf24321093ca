#include "scene_effects.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "shclip/errors.h"
#include "shclip/spherical_harmonics.h"

namespace shclip::host {

double evaluate_zonal_emission_profile(const std::vector<double>& legendre_coefficients, double cos_theta) {
  double sum = 0.0;
  for (std::size_t l = 0; l < legendre_coefficients.size(); ++l)
    sum += legendre_coefficients[l] * legendre_polynomial(static_cast<int>(l), cos_theta);
  return sum;
}

void check_zonal_emission_profile(const std::vector<double>& legendre_coefficients) {
  if (legendre_coefficients.empty() || legendre_coefficients.size() > kMaximumEmissionProfileOrder)
    throw InvalidInput(std::to_string(legendre_coefficients.size()) + " coefficients (a zonal profile has 1 to " +
                       std::to_string(kMaximumEmissionProfileOrder) + ")");
  double largest = 0.0;
  for (std::size_t l = 0; l < legendre_coefficients.size(); ++l) {
    if (!std::isfinite(legendre_coefficients[l]))
      throw InvalidInput("coefficient " + std::to_string(l) + " is not finite");
    largest = std::max(largest, std::abs(legendre_coefficients[l]));
  }
  for (int i = 0; i < kEmissionProfileCheckPoints; ++i) {
    const double cos_theta = static_cast<double>(i) / (kEmissionProfileCheckPoints - 1);
    const double value = evaluate_zonal_emission_profile(legendre_coefficients, cos_theta);
    if (value < -1e-9 * largest) {
      std::ostringstream text;
      text << "the profile is negative (" << value << ") at cos theta = " << cos_theta
           << " (emitted radiance must be >= 0 over the front hemisphere)";
      throw InvalidInput(text.str());
    }
  }
}

PhaseFunctionKind parse_phase_function_kind(const std::string& name) {
  if (name == "isotropic") return PhaseFunctionKind::isotropic;
  if (name == "henyey-greenstein") return PhaseFunctionKind::henyey_greenstein;
  if (name == "schlick") return PhaseFunctionKind::schlick;
  throw InvalidInput("unknown phase function \"" + name + "\" (isotropic, henyey-greenstein, schlick)");
}

HomogeneousMedium make_homogeneous_medium(double extinction, glm::dvec3 albedo, PhaseFunctionKind phase,
                                          double phase_parameter) {
  if (!std::isfinite(extinction) || !(extinction > 0.0))
    throw InvalidInput("extinction " + std::to_string(extinction) +
                       " must be finite and > 0 (1/m; leave the medium out for none)");
  for (int c = 0; c < 3; ++c)
    if (!(albedo[c] >= 0.0 && albedo[c] <= 1.0))
      throw InvalidInput("albedo channel " + std::to_string(c) + " is " + std::to_string(albedo[c]) +
                         " (must be in [0, 1])");
  if (phase == PhaseFunctionKind::isotropic) {
    if (phase_parameter != 0.0) throw InvalidInput("the isotropic phase function takes no parameter");
  } else if (!(phase_parameter > -1.0 && phase_parameter < 1.0)) {
    throw InvalidInput(std::string(phase == PhaseFunctionKind::henyey_greenstein ? "g" : "k") + " = " +
                       std::to_string(phase_parameter) + " must be in (-1, 1)");
  }
  return HomogeneousMedium{extinction, albedo, phase, phase_parameter};
}

}  // namespace shclip::host
