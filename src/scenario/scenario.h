// A scenario: one fully validated run description (SPEC §6). Every value is filled, either
// from the file or from the declared default, and echoed as scenario.resolved.json.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/params.h"

namespace fb {

inline constexpr int kSchemaVersion = 1;

struct TypedSection {
  std::string type;
  ParamValues values;
};

struct ControllerSection {
  std::string type;    // registry name
  std::string preset;  // "" when none
  std::string mode;    // the value of its "mode" parameter; "" when it has none (HI, AHI)
  ParamValues values;
};

struct Scenario {
  std::string name;  // run name: the file's name, plus "-<variant>" for variants
  std::string description;
  std::string source;  // the file it came from
  std::uint64_t seed = 1;
  TypedSection plant;
  TypedSection workpiece;
  ParamValues physics;
  ParamValues control;  // period_s
  ControllerSection controller;
  ParamValues task;
  ParamValues sensor;
  ParamValues metrics;
  ParamValues outputs;
  nlohmann::ordered_json resolved;  // the echo: every section, every default filled

  double period_s() const { return control.Num("period_s"); }
  double timestep_s() const { return physics.Num("timestep_s"); }
};

// One override from the command line: --set /json/pointer=VALUE. VALUE is parsed as JSON when
// it is valid JSON, otherwise taken as a string.
struct Override {
  std::string pointer;
  nlohmann::json value;
};
Override ParseOverride(const std::string& text);  // throws InputError

// Loads a scenario file: one scenario, or one per entry of its "variants" list. Overrides under
// /variants edit the file's list before the merge, as the same value in the file would; the
// others are applied to each merged variant before validation (they win over the variant). Throws
// InputError naming the file and JSON path. only: shell-style patterns (fnmatch) on run names; when
// non-empty, only the matching runs are validated and returned.
std::vector<Scenario> LoadScenarioFile(const std::string& path,
                                       const std::vector<Override>& overrides = {},
                                       const std::vector<std::string>& only = {});

// Validates an already parsed document (the same rules; used by tests and the loader).
std::vector<Scenario> LoadScenarioJson(const nlohmann::json& doc, const std::string& source,
                                       const std::vector<Override>& overrides = {},
                                       const std::vector<std::string>& only = {});

}  // namespace fb
