#include "scenario/schema.h"

namespace fb {

const SectionType* FindType(const std::vector<SectionType>& types, const std::string& name) {
  for (const SectionType& t : types)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace fb
