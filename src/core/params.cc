#include "core/params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/text.h"

namespace fb {
namespace {}  // namespace

std::string ParamSpec::RangeText() const {
  if (kind == ParamKind::kChoice) {
    std::string s = "one of: ";
    for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
    return s;
  }
  if (kind == ParamKind::kBool) return "true or false";
  if (kind == ParamKind::kString) return "a non-empty name";
  std::string s = (min_exclusive || std::isinf(min)) ? "(" : "[";
  s += NumberText(min) + ", " + NumberText(max);
  s += (max_exclusive || std::isinf(max)) ? ")" : "]";
  if (kind == ParamKind::kInteger) s = "a whole number in " + s;
  return s;
}

bool ParamSpec::InRange(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_exclusive ? !(v > min) : !(v >= min)) return false;
  if (max_exclusive ? !(v < max) : !(v <= max)) return false;
  if (kind == ParamKind::kInteger && v != std::floor(v)) return false;
  return true;
}

ParamSpec NumberParam(std::string name, double def, double min, double max, std::string desc) {
  ParamSpec p;
  p.name = std::move(name);
  p.default_value = def;
  p.min = min;
  p.max = max;
  p.description = std::move(desc);
  return p;
}

ParamSpec PositiveParam(std::string name, double def, std::string desc) {
  ParamSpec p = NumberParam(std::move(name), def, 0.0, std::numeric_limits<double>::infinity(),
                            std::move(desc));
  p.min_exclusive = true;
  return p;
}

ParamSpec NonNegativeParam(std::string name, double def, std::string desc) {
  return NumberParam(std::move(name), def, 0.0, std::numeric_limits<double>::infinity(),
                     std::move(desc));
}

ParamSpec IntegerParam(std::string name, double def, double min, double max, std::string desc) {
  ParamSpec p = NumberParam(std::move(name), def, min, max, std::move(desc));
  p.kind = ParamKind::kInteger;
  return p;
}

ParamSpec BoolParam(std::string name, bool def, std::string desc) {
  ParamSpec p = NumberParam(std::move(name), def ? 1.0 : 0.0, 0.0, 1.0, std::move(desc));
  p.kind = ParamKind::kBool;
  return p;
}

ParamSpec ChoiceParam(std::string name, std::vector<std::string> choices, std::string def,
                      std::string desc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::kChoice;
  p.choices = std::move(choices);
  p.default_choice = std::move(def);
  p.description = std::move(desc);
  return p;
}

ParamSpec StringParam(std::string name, std::string def, std::string desc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::kString;
  p.default_choice = std::move(def);
  p.description = std::move(desc);
  return p;
}

const ParamSpec* FindParam(const ParamTable& table, const std::string& name) {
  for (const ParamSpec& p : table)
    if (p.name == name) return &p;
  return nullptr;
}

double ParamValues::Num(const std::string& name) const {
  auto it = numbers_.find(name);
  if (it == numbers_.end()) throw std::logic_error("undeclared numeric parameter '" + name + "'");
  return it->second;
}

const std::string& ParamValues::Choice(const std::string& name) const {
  auto it = choices_.find(name);
  if (it == choices_.end()) throw std::logic_error("undeclared choice parameter '" + name + "'");
  return it->second;
}

ParamValues ParamValues::Defaults(const ParamTable& table) {
  ParamValues v;
  for (const ParamSpec& p : table) {
    if (p.kind == ParamKind::kChoice || p.kind == ParamKind::kString)
      v.SetChoice(p.name, p.default_choice);
    else
      v.SetNum(p.name, p.default_value);
  }
  return v;
}

}  // namespace fb
