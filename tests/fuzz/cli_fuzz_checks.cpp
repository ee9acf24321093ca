// check_cli_on_input (fuzz_checks.h): the CLI's input path on arbitrary bytes, built from the
// CLI's own sources (tools/shclip_cli: line_reader, json_event_reader, query_parser, the CPU
// backend), not a copy.
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "cpu_query_backend.h"
#include "fuzz_checks.h"
#include "line_reader.h"
#include "query_parser.h"

namespace shclip::fuzz {
namespace {

// The line-length limit of this harness: small, so the too-long path is reached too (the CLI's
// own is 16 MiB).
constexpr std::size_t kMaxLineLength = 4096;

// Every backend the CPU offers: float and double, Legendre and ZHF.
struct Backends {
  std::vector<std::unique_ptr<cli::QueryBackend>> all;
  std::vector<bool> single;
  Backends() {
    for (cli::Precision precision : {cli::Precision::double_precision, cli::Precision::single})
      for (IntegrationMethod method : {IntegrationMethod::legendre, IntegrationMethod::zonal_harmonic_factorization}) {
        all.push_back(cli::make_cpu_query_backend(precision, method));
        single.push_back(precision == cli::Precision::single);
      }
  }
};

std::string check_answer(const cli::Query& query, const cli::QueryResult& result, bool single) {
  if (!result.error.empty()) {
    // A failed query names its problem; the integrators never produce NaN or Inf.
    if (result.error.find("non-finite") != std::string::npos) return "backend: " + result.error;
    return {};
  }
  const double tolerance = single ? 1e-3 : 1e-9;
  // A self-intersecting polygon counts parts of the sphere several times (a signed sum of its
  // fan triangles), and clipping (to the normal, then a clamped lobe's hemisphere) adds vertices.
  const double windings = 2.25 * double(query.polygon.size()) + 2;
  const double sqrt_four_pi = windings * std::sqrt(4 * std::numbers::pi);
  if (result.basis.size() != std::size_t(query.order) * std::size_t(query.order)) return "wrong basis count";
  for (double value : result.basis)
    if (!std::isfinite(value) || std::fabs(value) > sqrt_four_pi * (1 + tolerance) + tolerance)
      return "basis integral " + std::to_string(value) + " out of bounds";
  if (query.has_coefficients || query.lobe) {
    if (!result.integral) return "no integral";
    double bound = 0, absolute_sum = 0;
    if (query.has_coefficients) {
      for (double c : query.coefficients) bound += c * c, absolute_sum += std::fabs(c);
      bound = sqrt_four_pi * std::sqrt(bound);
    } else {
      bound = windings * zonal_lobe_integral_bound(
                             LobeShape<double>{query.lobe->kind, query.lobe->exponent, query.lobe->g}, query.order);
    }
    const double value = *result.integral;
    if (!std::isfinite(value) || std::fabs(value) > bound * (1 + tolerance) + tolerance * (1 + absolute_sum))
      return "integral " + std::to_string(value) + " exceeds its bound " + std::to_string(bound);
  }
  return {};
}

}  // namespace

std::string check_cli_on_input(const std::uint8_t* data, std::size_t size) {
  static const Backends backends;
  // The bytes as standard input: a memory file read by the CLI's LineReader.
  const int file = memfd_create("shclip-fuzz-input", 0);
  if (file < 0) return "memfd_create failed";
  std::size_t written = 0;
  while (written < size) {
    const ssize_t count = ::write(file, data + written, size - written);
    if (count <= 0) {
      ::close(file);
      return "writing the memory file failed";
    }
    written += std::size_t(count);
  }
  ::lseek(file, 0, SEEK_SET);
  cli::LineReader reader(file, kMaxLineLength);
  cli::QueryDefaults defaults;
  defaults.order = 4;
  std::vector<cli::Query> queries(1);
  std::vector<cli::QueryResult> results(1);
  std::string error, failure;
  std::string_view line;
  while (failure.empty()) {
    const cli::LineReader::Next next = reader.next(line);
    if (next == cli::LineReader::Next::none) {
      if (reader.at_end()) break;
      reader.fill();
      continue;
    }
    if (next == cli::LineReader::Next::too_long || cli::is_blank_line(line)) continue;
    if (!cli::parse_query(line, defaults, queries[0], error)) {
      if (error.empty()) failure = "parse_query failed without a message";
      continue;
    }
    for (std::size_t b = 0; b < backends.all.size() && failure.empty(); ++b) {
      backends.all[b]->run(std::span<const cli::Query>(queries), std::span<cli::QueryResult>(results));
      failure = check_answer(queries[0], results[0], backends.single[b]);
    }
  }
  ::close(file);
  return failure;
}

}  // namespace shclip::fuzz
