// The checks the fuzz targets (libFuzzer, clang builds) and the randomized property test (every
// build, label unit) run on one input. Each takes arbitrary bytes and returns an empty string when
// every property holds, or a description of the first violation. Crashes, hangs and sanitizer
// reports are caught by the harness around them.
//
//  - check_integrators_on_input: the bytes decode to a polygon (random and adversarial vertices:
//    raw floats including NaN, infinities, huge and tiny coordinates, duplicates, antipodes,
//    near-duplicates, exactly collinear vertices on a small integer grid), an optional clipping
//    normal, an order (valid or not), a precision, a method, an SH vector and a zonal lobe. Every
//    public integrator must either throw shclip::InvalidInput or return finite values within the
//    bounds that hold for any region R of the sphere, times the number of times a self-
//    intersecting polygon can cover a point (at most its vertex count): |integral of y_i| <=
//    sqrt(4 pi) (Cauchy-Schwarz, |R| <= 4 pi, |y_i|_2 = 1), |integral of f| <= sqrt(4 pi) |f|_2,
//    |Omega| <= 4 pi, a normalised Phong lobe <= 1, a clamped cosine <= pi; the unguarded boundary
//    route must be finite (not bounded: the ZHF route's error may be large there by design).
//  - check_cli_on_input: the bytes are the CLI's standard input. They go through the CLI's own
//    LineReader (from a memory file), query parser and CPU backend (tools/shclip_cli, the same
//    sources as the tool), in float and double with both methods: parsing must not throw, and an
//    answer is either an error message or finite values within the bounds above.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "shclip/zonal_lobes.h"

namespace shclip::fuzz {

std::string check_integrators_on_input(const std::uint8_t* data, std::size_t size);
std::string check_cli_on_input(const std::uint8_t* data, std::size_t size);

// The bound on |integral over any region| of one zonal lobe of a valid shape at `order`: pi for
// the clamped cosine, 1 for a normalised Phong lobe with an integer exponent (both clamped,
// non-negative), sqrt(4 pi) |c|_2 for an order-N truncation with coefficients c.
double zonal_lobe_integral_bound(const LobeShape<double>& shape, int order);

}  // namespace shclip::fuzz
