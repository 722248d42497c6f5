// A section type: what a scenario section of one kind declares (SPEC §6). Upper layers register
// their types (controllers, plants, workpieces, the sensor, metrics and outputs sections) into
// the scenario loader as SectionTypes, so the loader depends on nothing above core.
#pragma once

#include <any>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/config.h"

namespace fb {

// What a cross-field check may need besides its own section.
struct SectionContext {
  double period_s = 0.0;    // control period T
  double timestep_s = 0.0;  // physics timestep
};

struct SectionType {
  std::string name;     // the section's "type" value ("" for a section without one)
  std::string summary;  // one line for `forcebench list`
  ParamTable table;     // from the struct's Visit()
  // The typed struct from validated values.
  std::function<std::any(const ParamValues&)> bind;
  // Cross-field rule after range validation: "" when fine, else "<key>: <message>". May be empty.
  std::function<std::string(const std::any&, const SectionContext&)> check;
};

// The SectionType of config struct T (core/config.h).
template <class T>
SectionType SectionOf(std::string name, std::string summary,
                      std::string (*check)(const T&, const SectionContext&) = nullptr) {
  SectionType t;
  t.name = std::move(name);
  t.summary = std::move(summary);
  t.table = TableOf<T>();
  t.bind = [](const ParamValues& v) { return std::any(FromValues<T>(v)); };
  if (check)
    t.check = [check](const std::any& a, const SectionContext& cx) {
      return check(std::any_cast<const T&>(a), cx);
    };
  return t;
}

// A named set of parameter values for one controller type (and, for DAHI, one mode).
struct PresetValue {
  PresetValue(std::string n, double v) : name(std::move(n)), number(v) {}
  PresetValue(std::string n, const char* c) : name(std::move(n)), choice(c) {}
  std::string name;
  double number = 0.0;
  std::string choice;  // non-empty for choice parameters
};
struct Preset {
  std::string name;        // e.g. "paper-sim"
  std::string controller;  // registry name
  std::string mode;        // "" = any; else the value of the controller's "mode" parameter
  std::vector<PresetValue> values;
  std::string rationale;
};

}  // namespace fb
