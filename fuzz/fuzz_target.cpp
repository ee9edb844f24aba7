// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer driver for one of the inputs of FuzzInputs.h, chosen at build time by
// OCEANRL_FUZZ_INPUT. OCEANRL_FUZZ_FORMAT 1 or 2 tries only netCDF-3 ("CDF") or only
// netCDF-4/HDF5 ("\x89HDF") inputs: the NetCDF targets are built once for each, so that
// the HDF5 inputs do not crowd out the rest of the code. The program's own
// refusals (DataError, SettingsError, UsageError) are normal outcomes; any other exception is
// reported and aborts, so libFuzzer saves the input.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "FuzzInputs.h"
#include "ocean/IsolatedRead.h"

// Files are read in a child process (ocean/IsolatedRead.h), so a crash or hang inside HDF5 is
// a clean refusal; the limits are tighter than a user's so a slow input costs little.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  oceanrl::setReadLimits(oceanrl::ReadLimits{10.0, std::uint64_t(1) << 30});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#if OCEANRL_FUZZ_FORMAT == 1 || OCEANRL_FUZZ_FORMAT == 2
  const char* signature = OCEANRL_FUZZ_FORMAT == 1 ? "CDF" : "\x89HDF";
  if (size < std::strlen(signature) || std::memcmp(data, signature, std::strlen(signature)) != 0)
    return -1;  // not this target's format: keep it out of the corpus
#endif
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
