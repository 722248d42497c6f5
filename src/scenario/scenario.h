// A scenario: one fully validated run description (docs/reference/scenario.md). Every value is
// filled, either from the file or from the declared default, and echoed as
// scenario.resolved.json.
#pragma once

#include <any>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/schema.h"
#include "scenario/sections.h"

namespace fb {

inline constexpr int kSchemaVersion = 1;  // of scenario files

// A section whose struct is declared above the scenario layer (a plant, a workpiece, the
// sensor, ...): its type name and the typed struct, which As<T>() gives back.
struct Section {
  std::string type;  // the "type" key; "" for sections without one
  std::any config;

  template <class T>
  const T& As() const {
    const T* p = std::any_cast<T>(&config);
    if (!p) throw std::logic_error("section \"" + type + "\" read as the wrong struct");
    return *p;
  }
  template <class T>
  T& As() {
    T* p = std::any_cast<T>(&config);
    if (!p) throw std::logic_error("section \"" + type + "\" read as the wrong struct");
    return *p;
  }
};

// A value a scaled preset resolved to for this scenario (scenario/preset_file.h).
struct ScaledPresetValue {
  std::string name;  // the parameter
  std::string rule;  // e.g. "1/f_d"
  double factor = 1.0;
  double value = 0.0;  // the value used: the preset's value times factor
};

// The /control/controller section: the controller's typed parameters and the preset they came
// from.
struct ControllerSection : Section {
  std::string preset;                     // "" when none; a preset file's path made absolute
  std::string preset_source;              // the preset file the values came from
  std::vector<ScaledPresetValue> scaled;  // the values the preset's scaling rules set
  std::string mode;  // the value of its "mode" parameter; "" when it has none (HI, AHI)
};

// One run as loaded: every section validated and typed, every default filled.
struct Scenario {
  std::string name;  // run name: the file's name, plus "-<variant>" for variants
  std::string description;
  std::string source;  // the file it came from
  std::uint64_t seed = 1;
  Section plant;
  Section workpiece;
  PhysicsParams physics;
  ControlParams control;
  ControllerSection controller;
  TaskParams task;
  Section sensor;
  Section metrics;
  Section outputs;
  nlohmann::ordered_json resolved;  // the echo: every section, every default filled

  double period_s() const { return control.period_s; }
  double timestep_s() const { return physics.timestep_s; }
};

// One override from the command line: --set /json/pointer=VALUE. VALUE is parsed as JSON when
// it is valid JSON, otherwise taken as a string.
struct Override {
  std::string pointer;
  nlohmann::json value;
  // Where the value comes from, for messages about it ("axis sigma of sweep.json"); "" is
  // "--set POINTER".
  std::string origin;
};
// Parses "/json/pointer=VALUE" (VALUE as JSON, else as a bare string); throws InputError naming
// the text when it is not of that form or not UTF-8.
Override ParseOverride(const std::string& text);

// Loads a scenario file: one scenario, or one per entry of its "variants" list. Overrides under
// /variants edit the file's list before the merge, as the same value in the file would; the
// others are applied to each merged variant before validation (they win over the variant). Throws
// InputError naming the file and JSON path. only: shell-style patterns (fnmatch) on run names; when
// non-empty, only the matching runs are validated and returned.
std::vector<Scenario> LoadScenarioFile(const ScenarioSchema& schema, const std::string& path,
                                       const std::vector<Override>& overrides = {},
                                       const std::vector<std::string>& only = {});

// The run names a scenario document defines, its name or one per variant, as far as the
// document has them (nothing is validated): for a message listing what --only could match.
std::vector<std::string> RunNamesOf(const nlohmann::json& doc);

// Validates an already parsed document (the same rules; used by tests and the loader).
std::vector<Scenario> LoadScenarioJson(const ScenarioSchema& schema, const nlohmann::json& doc,
                                       const std::string& source,
                                       const std::vector<Override>& overrides = {},
                                       const std::vector<std::string>& only = {});

}  // namespace fb
