#include "fuzz/scenario_fuzz.h"

#include <stdexcept>

#include "core/errors.h"
#include "runner/schema.h"
#include "scenario/json_strict.h"
#include "scenario/scenario.h"

namespace fb::fuzz {
namespace {

const std::string kMarker = "\n--set ";

void CheckMessage(const InputError& e) {
  const std::string what = e.what();
  if (what.find('\n') != std::string::npos || what.find('\r') != std::string::npos)
    throw std::logic_error("an error message spans several lines: " + what);
  if (what.size() > InputError::kMaxBytes)
    throw std::logic_error("an error message is longer than the bound: " + what);
  if (!IsValidUtf8(what)) throw std::logic_error("an error message is not UTF-8: " + what);
}

}  // namespace

FuzzInput SplitFuzzInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  FuzzInput in;
  std::size_t at = text.find(kMarker);
  in.scenario = text.substr(0, at);
  while (at != std::string::npos) {
    const std::size_t begin = at + kMarker.size();
    at = text.find(kMarker, begin);
    in.sets.push_back(text.substr(begin, at == std::string::npos ? at : at - begin));
  }
  return in;
}

std::string JoinFuzzInput(const FuzzInput& in) {
  std::string text = in.scenario;
  for (const std::string& s : in.sets) text += kMarker + s;
  return text;
}

void FuzzScenarioInput(const std::uint8_t* data, std::size_t size) {
  const FuzzInput in = SplitFuzzInput(data, size);
  try {
    std::vector<Override> overrides;
    for (const std::string& s : in.sets) overrides.push_back(ParseOverride(s));
    const nlohmann::json doc = ParseStrictJson(in.scenario, "fuzz.json");
    for (const Scenario& s : LoadScenarioJson(doc, "fuzz.json", overrides)) {
      // What a run writes first: the resolved echo must always be writable.
      const std::string echo = s.resolved.dump(2);
      if (echo.empty()) throw std::logic_error("empty resolved scenario");
    }
  } catch (const InputError& e) {
    CheckMessage(e);
  }
}

}  // namespace fb::fuzz
