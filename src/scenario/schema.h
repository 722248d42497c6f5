// What the scenario loader validates against, registered from above (the scenario layer
// depends on core only: docs/design/index.md). The runner assembles the schema of the shipped
// controllers, plants and workpieces (runner/schema.h).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/section.h"
#include "scenario/sections.h"

namespace fb {

struct ScenarioSchema {
  std::vector<SectionType> plants;
  std::vector<SectionType> workpieces;
  std::vector<SectionType> controllers;
  // The (plant, workpiece) types that can be combined.
  std::vector<std::pair<std::string, std::string>> pairs;
  SectionType sensor, metrics, outputs;
  // Presets are files, found when a scenario names one (scenario/preset_file.h).

  // The scenario layer's own sections.
  SectionType physics = SectionOf<PhysicsParams>("", "");
  SectionType control = SectionOf<ControlParams>("", "");
  SectionType task = SectionOf<TaskParams>("", "");
};

// The entry called name, or nullptr.
const SectionType* FindType(const std::vector<SectionType>& types, const std::string& name);
// The names of the entries, in order.
std::vector<std::string> TypeNames(const std::vector<SectionType>& types);
// "unknown controller \"damper\"; registered: hi, ahi, dahi, pi (...--plugin...)": the message
// for a controller name that is not registered, with the closest registered name.
std::string UnknownController(const std::string& name, const std::vector<SectionType>& controllers);

}  // namespace fb
