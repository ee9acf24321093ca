// The fuzz targets' checks (fuzz_checks.h) as a randomized property test, so that builds without
// libFuzzer (GCC, CI) run them too: random byte strings for the integrators, and random mutations
// of the seed corpus (tests/fuzz/corpus/cli) plus generated queries for the CLI. Deterministic
// (fixed seeds). SHCLIP_FUZZ_ITERATIONS scales the number of inputs (default 1: a few seconds;
// tests/fuzz/README.md gives the long run).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_checks.h"
#include "testing/random_polygons.h"

namespace shclip::fuzz {
namespace {

int iteration_scale() {
  const char* text = std::getenv("SHCLIP_FUZZ_ITERATIONS");
  const int scale = text ? std::atoi(text) : 1;
  return scale > 0 ? scale : 1;
}

std::vector<std::uint8_t> random_bytes(testing::SplitMix64& random, int max_length) {
  std::vector<std::uint8_t> bytes(random.integer(0, max_length));
  for (std::uint8_t& b : bytes) b = std::uint8_t(random.next());
  return bytes;
}

TEST(FuzzProperties, IntegratorsOnRandomAndAdversarialInputs) {
  testing::SplitMix64 random(20261214);
  const int count = 4000 * iteration_scale();
  int failures = 0;
  for (int i = 0; i < count && failures < 5; ++i) {
    std::vector<std::uint8_t> bytes = random_bytes(random, 400);
    // Half of the inputs bias the tags toward the adversarial ones (duplicates, antipodes,
    // near-duplicates, the integer grid, scaling) by rewriting every fourth byte.
    if (i % 2)
      for (std::size_t k = 3; k < bytes.size(); k += 4) bytes[k] = std::uint8_t(2 + random.integer(0, 4));
    const std::string failure = check_integrators_on_input(bytes.data(), bytes.size());
    if (!failure.empty()) {
      ++failures;
      std::ostringstream hex;
      for (std::uint8_t b : bytes) hex << std::hex << int(b) << ' ';
      ADD_FAILURE() << failure << "\ninput: " << hex.str();
    }
  }
}

std::vector<std::string> seed_lines() {
  std::vector<std::string> lines;
  for (const auto& entry : std::filesystem::directory_iterator(SHCLIP_FUZZ_CLI_CORPUS)) {
    std::ifstream file(entry.path());
    for (std::string line; std::getline(file, line);) lines.push_back(line);
  }
  return lines;
}

// A query with random numbers, some of them extreme.
std::string generated_query(testing::SplitMix64& random) {
  static const char* extremes[] = {"0", "-0", "1e308", "-1e308", "1e-320", "2e-308", "1e400", "3", "-1", "0.5"};
  const auto number = [&]() -> std::string {
    if (random.uniform() < 0.2) return extremes[random.integer(0, 9)];
    return std::to_string(random.uniform(-2, 2));
  };
  std::string text = "{\"polygon\": [";
  const int vertices = random.integer(0, 34);
  for (int v = 0; v < vertices; ++v)
    text += (v ? ",[" : "[") + number() + "," + number() + "," + number() + "]";
  const int order = random.integer(-1, 42);
  text += "], \"order\": " + std::to_string(order);
  if (random.uniform() < 0.3) text += ", \"normal\": [" + number() + "," + number() + "," + number() + "]";
  const double kind = random.uniform();
  if (kind < 0.3) {
    static const char* kinds[] = {"cosine", "phong", "hg", "schlick", "gauss"};
    text += ", \"lobe\": {\"kind\": \"" + std::string(kinds[random.integer(0, 4)]) + "\", \"axis\": [" + number() +
            "," + number() + "," + number() + "], \"exponent\": " + number() + ", \"g\": " + number() + "}";
  } else if (kind < 0.6 && order >= 0) {
    text += ", \"coeffs\": [";
    const int count = order * order + random.integer(-1, 1);
    for (int c = 0; c < count; ++c) text += (c ? "," : "") + number();
    text += "]";
  }
  return text + "}";
}

TEST(FuzzProperties, CliOnMutatedSeedsAndGeneratedQueries) {
  const std::vector<std::string> seeds = seed_lines();
  ASSERT_FALSE(seeds.empty());
  testing::SplitMix64 random(20261215);
  const int count = 1500 * iteration_scale();
  int failures = 0;
  for (int i = 0; i < count && failures < 5; ++i) {
    std::string input;
    if (i % 3 == 0) {
      input = generated_query(random);
    } else {
      // A few seed lines, mutated: bytes flipped, inserted, deleted, or a splice of two lines.
      for (int line = random.integer(1, 3); line > 0; --line) input += seeds[random.integer(0, int(seeds.size()) - 1)] + "\n";
      for (int mutation = random.integer(1, 6); mutation > 0 && !input.empty(); --mutation) {
        const std::size_t at = std::size_t(random.integer(0, int(input.size()) - 1));
        switch (random.integer(0, 3)) {
          case 0: input[at] = char(random.next()); break;
          case 1: input.insert(at, 1, "[]{},:\"0123456789.eE-+ \n\\u"[random.integer(0, 25)]); break;
          case 2: input.erase(at, std::size_t(random.integer(1, 8))); break;
          default: input += input.substr(at, std::size_t(random.integer(1, 40))); break;
        }
      }
    }
    const std::string failure =
        check_cli_on_input(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    if (!failure.empty()) {
      ++failures;
      ADD_FAILURE() << failure << "\ninput: " << input;
    }
  }
}

}  // namespace
}  // namespace shclip::fuzz
