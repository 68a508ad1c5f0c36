// One libFuzzer target (CSD_FUZZ_TARGET names a csdfuzz::Target): aborts, which libFuzzer
// records as a crash with its input, whenever run_one reports something csd must not do.
#include "fuzz_inputs.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  const std::string what = csdfuzz::run_one(csdfuzz::Target::CSD_FUZZ_TARGET, data, size);
  if (!what.empty()) {
    std::fprintf(stderr, "csd fuzz (%s): %s\n", csdfuzz::name(csdfuzz::Target::CSD_FUZZ_TARGET),
                 what.c_str());
    std::abort();
  }
  return 0;
}
