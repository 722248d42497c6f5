// The controller registry: one table row per controller, holding its name, parameter
// declaration, factory and cross-field check. Adding a controller is one new .h/.cc pair
// plus one row in registry.cc.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "core/params.h"

namespace fb {

struct ControllerEntry {
  std::string name;     // scenario /control/controller/type
  std::string summary;  // one line for `forcebench list`
  ParamTable (*params)();
  std::unique_ptr<Controller> (*make)(const ParamValues& v, double period_s);
  // Cross-field check after range validation: "" when fine, else "<key>: <message>".
  std::string (*check)(const ParamValues& v, double period_s);
  // Quantities reported beside the values used, e.g. the eq. 42 bound "sigma_bound".
  std::map<std::string, double> (*derived)(const ParamValues& v, double period_s);
};

const std::vector<ControllerEntry>& ControllerRegistry();
const ControllerEntry* FindController(const std::string& name);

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

const std::vector<Preset>& PresetTable();
// The preset for (name, controller, mode), or nullptr.
const Preset* FindPreset(const std::string& name, const std::string& controller,
                         const std::string& mode);

}  // namespace fb
