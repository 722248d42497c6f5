#include "core/params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/config.h"
#include "core/text.h"

namespace fb {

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

ParamSpec Number(std::string name, double min, double max, std::string desc) {
  ParamSpec p;
  p.name = std::move(name);
  p.min = min;
  p.max = max;
  p.description = std::move(desc);
  return p;
}

ParamSpec Positive(std::string name, std::string desc) {
  ParamSpec p =
      Number(std::move(name), 0.0, std::numeric_limits<double>::infinity(), std::move(desc));
  p.min_exclusive = true;
  return p;
}

ParamSpec NonNegative(std::string name, std::string desc) {
  return Number(std::move(name), 0.0, std::numeric_limits<double>::infinity(), std::move(desc));
}

ParamSpec Integer(std::string name, double min, double max, std::string desc) {
  ParamSpec p = Number(std::move(name), min, max, std::move(desc));
  p.kind = ParamKind::kInteger;
  return p;
}

ParamSpec Flag(std::string name, std::string desc) {
  ParamSpec p = Number(std::move(name), 0.0, 1.0, std::move(desc));
  p.kind = ParamKind::kBool;
  return p;
}

ParamSpec Choice(std::string name, std::vector<std::string> choices, std::string desc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::kChoice;
  p.choices = std::move(choices);
  p.description = std::move(desc);
  return p;
}

ParamSpec Text(std::string name, std::string desc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::kString;
  p.description = std::move(desc);
  return p;
}

}  // namespace fb
