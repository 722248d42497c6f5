// libFuzzer target (FB_FUZZ=ON, clang): scripts/fuzz.sh builds and runs it.
#include <cstddef>
#include <cstdint>

#include "fuzz/scenario_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fb::fuzz::FuzzScenarioInput(data, size);
  return 0;
}
