#include "help_text.h"

#include <string>

namespace shclip::cli {

namespace {

constexpr const char* kConventions = R"(Conventions:
  - Order N means the bands l < N: N^2 coefficients, coefficient (l, m) at index l(l+1)+m.
  - Real spherical harmonics with the Condon-Shortley phase (as in Sloan 2008 and PBRT):
    y(1,-1) = -sqrt(3/(4 pi)) y,  y(1,0) = sqrt(3/(4 pi)) z,  y(1,1) = -sqrt(3/(4 pi)) x.
  - A polygon whose vertices run counter-clockwise as seen from the centre is positive;
    reversing the vertex order negates every integral.
  - Vertices are directions from the centre: any positive scaling gives the same polygon.
    Edges are the minor great-circle arcs between consecutive vertices.
)";

}  // namespace

const char* main_usage_text() {
  return "Usage: shclip <command> [options]\n"
         "       shclip integrate [--order N] [--precision float|double] [--method legendre|zhf]\n"
         "                        [--backend cpu|gl|vulkan] < queries.jsonl\n"
         "Run 'shclip --help' for more.\n";
}

const char* main_help_text() {
  static const std::string text = std::string(R"(shclip: integrates spherical-harmonic expansions over spherical polygons.

Usage: shclip <command> [options]

Commands:
  integrate   Read JSON queries on stdin, one per line (a polygon, an order, optionally SH
              coefficients, a clipping normal or a lobe), and write one JSON line per query:
              the SH basis integrals over the polygon and the requested integral.
              'shclip integrate --help' documents the query and answer formats.

Options:
  -h, --help  Show this help and exit.
  --version   Print the version and exit.

)") + kConventions + R"(
Exit status: 0 on success, 1 when an input line failed (see 'shclip integrate --help'),
2 for bad command-line usage (an unknown command or option, or a bad option value).
)";
  return text.c_str();
}

const char* integrate_usage_text() {
  return "Usage: shclip integrate [--order N] [--precision float|double] [--method legendre|zhf]\n"
         "                        [--backend cpu|gl|vulkan] < queries.jsonl\n"
         "Run 'shclip integrate --help' for more.\n";
}

const char* integrate_help_text() {
  static const std::string text = std::string(R"(Usage: shclip integrate [--order N] [--precision float|double] [--method legendre|zhf]
                        [--backend cpu|gl|vulkan] < queries.jsonl

Reads one JSON query per line on stdin and writes one JSON line per query to stdout, in input
order. Blank lines are skipped (no output line). Input is streamed: memory does not grow with
the input, and every answer is written before shclip waits for more input, so a program can
drive shclip through pipes one query at a time. Output is flushed after every line when stdout
is a terminal, otherwise after each batch of up to 64 lines and whenever input runs dry.

Options (also as --option=value):
  --order N                 Order for queries without "order": bands l < N, 1..40.
  --precision float|double  Compute in float or double (default: double on the cpu backend,
                            float on gl and vulkan). In float, the
                            inputs are rounded to float (directions after an exact rescaling
                            by a power of two, so any magnitude works).
  --method legendre|zhf     How the zonal integrals are computed (default: legendre):
                              legendre  Legendre boundary recurrence, stable to order 40;
                                        small polygons use a cubature rule;
                              zhf       zonal harmonic factorisation with axial moments
                                        (Belcour et al. 2018); loses accuracy as the order grows.
  --backend cpu|gl|vulkan   Where queries run (default: cpu, the reference library):
                              gl      the GLSL library's compute shader on OpenGL 4.5 (headless
                                      EGL: a real driver, or Mesa's llvmpipe);
                              vulkan  the same shader as SPIR-V on Vulkan 1.1 (the first real
                                      GPU, else lavapipe; on lavapipe the same queries
                                      in a fragment shader, since its compute pipeline
                                      compiles for over 20 minutes per 32-vertex tier;
                                      SHCLIP_VULKAN_QUERY_STAGE=compute|fragment
                                      chooses).
                            The GPU backends compute in float only (--precision double is
                            refused, exit 2). They answer orders up to 24 (the GLSL tables'
                            limit; a higher order gets an error line) and polygons of up to 32
                            vertices, run 4096 queries per dispatch and validate input on the
                            host exactly like the cpu backend, so error lines are the same.
                            Shaders are compiled on first use per tier (orders 8, 16, 24 x 8 or
                            32 vertices). Software drivers take long the first time (Mesa
                            keeps a disk cache); with GALLIVM_PERF=nopt, measured on 2 cores:
                            llvmpipe ~18 s per tier, lavapipe 14 s for the order-8 tier and
                            ~8 minutes for the order-16 one; without nopt ~8x longer (order 8).
                            A backend that cannot start says why on stderr (exit 2).
  -h, --help                Show this help and exit.

Query, one JSON object per line:
  {"polygon": [[x,y,z], ...], "order": N, "coeffs": [...], "normal": [x,y,z], "id": any}
  polygon   3..32 vertices [x, y, z] (required). No vertex may be zero, and no two consecutive
            vertices (last and first included) may be antipodal.
  order     N, an integer in 1..40. Overrides --order; one of the two is required.
  coeffs    N^2 SH coefficients (index l(l+1)+m); the answer then has "integral": the integral
            over the polygon of sum_i coeffs[i] y_i.
  normal    [x, y, z], non-zero: first clip the polygon to the hemisphere dot(normal, x) >= 0
            (the polygon should lie in an open hemisphere, as any planar polygon seen from a
            point does).
  id        Any JSON value; echoed back in the answer as the same value (in compact form,
            numbers as written).
  lobe      Instead of coeffs: {"kind": K, "axis": [x,y,z], "exponent": n, "g": g}. The answer's
            "integral" is the integral over the (clipped) polygon of one zonal lobe around
            axis (non-zero); t is the cosine of the angle to the axis:
              cosine   max(0, t)                                 exact, needs order >= 2
              phong    (n+1)/(2 pi) max(0, t)^n, n = "exponent"  exact for an integer n >= 0,
                                                                 needs order >= n+1
              hg       Henyey-Greenstein (1-g^2) / (4 pi (1+g^2-2gt)^(3/2)), |g| < 1
              schlick  (1-k^2) / (4 pi (1-kt)^2), k = "g" (Schlick's k), |k| < 1
            hg, schlick and phong with a non-integer n are integrated as their order-N SH
            truncation. A missing "exponent" is 1 and a missing "g" is 0; a parameter the kind
            does not use is ignored. A query has coeffs or a lobe, not both.
  Unknown keys are ignored. null as the value of any key but "id" is the same as leaving
  the key out.
  Every number must be finite: JSON has no NaN or Infinity, and numbers that overflow (1e999)
  are rejected.

Answer, one JSON line per query:
  {"id": ..., "basis": [N^2 values], "integral": v}
  id        Only when the query has one.
  basis     Always: the integrals over the (clipped) polygon of the N^2 SH basis functions.
  integral  Only with coeffs or a lobe.
  An empty clipped region (the polygon entirely below the normal's horizon) answers zeros.
  Numbers are printed so that they read back exactly: in double precision each value with
  printf's %.17g; in float precision the computation is done in float and each float value is
  printed with %.9g (which reads back, rounded to float, to exactly that float).

Errors: a bad line gets {"id": ..., "error": "what is wrong"} on its own output line (with the
id when it could be read) and the following lines are still answered. Bad lines include
malformed JSON, non-finite numbers, fewer than 3 or more than 32 vertices, a zero vertex,
antipodal consecutive vertices, a zero normal, no order or one outside 1..40, the wrong number
of coefficients, an unknown lobe kind and a bad lobe parameter (and lines over 16 MiB).

Exit status: 0 when every line was answered, 1 when any line got an error line, 2 for bad
command-line usage (unknown option, bad value; message on stderr).

)") + kConventions + R"(
Example:
  echo '{"polygon": [[1,0,0],[0,0,1],[0,1,0]], "order": 2, "coeffs": [1,0,0,0], "id": 7}' |
    shclip integrate
  answers {"id":7,"basis":[0.443...,...],"integral":0.443...}: the octant's solid angle pi/2
  times y(0,0) = 1/sqrt(4 pi).
)";
  return text.c_str();
}

}  // namespace shclip::cli
