// The libFuzzer entry point of one fuzz target (clang builds): SHCLIP_FUZZ_CHECK names the check
// from fuzz_checks.h. A violated property aborts, which libFuzzer reports with the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string failure = shclip::fuzz::SHCLIP_FUZZ_CHECK(data, size);
  if (!failure.empty()) {
    std::fprintf(stderr, "shclip fuzz: property violated: %s\n", failure.c_str());
    std::abort();
  }
  return 0;
}
