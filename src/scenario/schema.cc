#include "scenario/schema.h"

namespace fb {

const SectionType* FindType(const std::vector<SectionType>& types, const std::string& name) {
  for (const SectionType& t : types)
    if (t.name == name) return &t;
  return nullptr;
}

const Preset* ScenarioSchema::FindPreset(const std::string& name, const std::string& controller,
                                         const std::string& mode) const {
  for (const Preset& p : presets)
    if (p.name == name && p.controller == controller && (p.mode.empty() || p.mode == mode))
      return &p;
  return nullptr;
}

}  // namespace fb
