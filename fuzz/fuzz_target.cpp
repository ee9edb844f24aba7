// libFuzzer driver for one of the inputs of FuzzInputs.h, chosen at build time by
// OCEANRL_FUZZ_INPUT. The program's own refusals (DataError, SettingsError, UsageError) are
// normal outcomes; any other exception is reported and aborts, so libFuzzer saves the input.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "FuzzInputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    oceanrl::fuzz::OCEANRL_FUZZ_INPUT(data, size);
  } catch (...) {
    if (oceanrl::fuzz::isCleanRefusal()) return 0;
    try {
      throw;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "oceanrl fuzz: unexpected exception: %s\n", e.what());
    } catch (...) {
      std::fprintf(stderr, "oceanrl fuzz: unexpected exception of unknown type\n");
    }
    std::abort();
  }
  return 0;
}
