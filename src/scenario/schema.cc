#include "scenario/schema.h"

#include "core/text.h"

namespace fb {

const SectionType* FindType(const std::vector<SectionType>& types, const std::string& name) {
  for (const SectionType& t : types)
    if (t.name == name) return &t;
  return nullptr;
}

std::vector<std::string> TypeNames(const std::vector<SectionType>& types) {
  std::vector<std::string> names;
  for (const SectionType& t : types) names.push_back(t.name);
  return names;
}

std::string UnknownController(const std::string& name,
                              const std::vector<SectionType>& controllers) {
  const std::vector<std::string> names = TypeNames(controllers);
  return "unknown controller " + Quoted(name) + DidYouMean(name, names) +
         "; registered: " + NameList(names) +
         " (a plugin's controllers are registered with --plugin FILE or FORCEBENCH_PLUGINS)";
}

}  // namespace fb
