// The fuzz entry over the scenario input boundary: the strict JSON parser, the --set parser,
// the variant merge and validation. Shared by the libFuzzer target (FB_FUZZ) and the corpus
// replay test of the normal build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fb::fuzz {

// One input: a scenario file's text, then any number of --set arguments, each introduced by
// "\n--set " (so an argument may hold newlines of its own).
struct FuzzInput {
  std::string scenario;
  std::vector<std::string> sets;
};
FuzzInput SplitFuzzInput(const std::uint8_t* data, std::size_t size);
std::string JoinFuzzInput(const FuzzInput& in);

// Loads the input as forcebench would. Bad input must end as an InputError whose message is
// one line of bounded length; anything else (another exception, a crash, a sanitizer report)
// is a finding. Throws std::logic_error when an invariant is broken.
void FuzzScenarioInput(const std::uint8_t* data, std::size_t size);

}  // namespace fb::fuzz
