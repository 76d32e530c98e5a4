// The libFuzzer entry point of one fuzz target, hs_fuzz_<name>, built with HS_FUZZ_TARGET="<name>"
// (tests/fuzz/CMakeLists.txt). A refusal is an ordinary outcome; anything that escapes the target
// (FuzzTargets.h) ends the process, which libFuzzer reports with the input that did it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hs::fuzz::Target* const target = [] {
    const hs::fuzz::Target* t = hs::fuzz::findTarget(HS_FUZZ_TARGET);
    if (!t) {
      std::fprintf(stderr, "no fuzz target named %s\n", HS_FUZZ_TARGET);
      std::abort();
    }
    return t;
  }();
  target->run({data, size});
  return 0;
}
