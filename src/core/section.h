// A section type: what a scenario section of one kind declares. Upper layers register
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

// A named set of parameter values for one controller type (and, for DAHI, one mode), read from
// a preset file (scenario/preset_file.h).
struct PresetValue {
  PresetValue(std::string n, double v) : name(std::move(n)), number(v) {}
  PresetValue(std::string n, const char* c) : name(std::move(n)), choice(c) {}
  PresetValue(std::string n, std::string c, bool) : name(std::move(n)), choice(std::move(c)) {}
  std::string name;
  double number = 0.0;
  std::string choice;  // non-empty for choice parameters
};
// How a preset's numbers follow the task (docs/reference/preset.md): each value named in rules is
// its value in `values` (derived for force_N and period_s) times a dimensionless factor of the
// scenario, exactly 1 at the reference point.
struct PresetScaling {
  double force_N = 0.0;   // f_d the values were derived for; 0 = no scaling
  double period_s = 0.0;  // T the values were derived for
  std::vector<std::pair<std::string, std::string>> rules;  // parameter -> rule (preset_file.h)
  std::string derivation;
};
struct Preset {
  std::string name;        // e.g. "paper-sim"
  std::string controller;  // registry name
  std::string mode;        // "" = any; else the value of the controller's "mode" parameter
  std::vector<PresetValue> values;
  std::string rationale;  // the file's "derivation"
  PresetScaling scaling;
  std::string source;  // the file it was read from
};

}  // namespace fb
