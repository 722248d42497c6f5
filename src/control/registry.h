// The controller registry: one table row per controller, holding its name, parameter
// declaration (its params struct's Visit), factory, cross-field check and derived values.
// Adding a controller is one new .h/.cc pair plus one row in registry.cc; a controller built
// outside forcebench adds its rows at run time from a plugin (control/plugin.h).
#pragma once

#include <any>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "control/controller.h"
#include "core/section.h"

namespace fb {

struct ControllerEntry {
  SectionType section;  // name (scenario /control/controller/type), summary, table, bind, check
  std::function<std::unique_ptr<Controller>(const std::any& params, double period_s)> make;
  // Reported in metrics.json's controller block: the values used that decide stability and
  // what they are judged against, e.g. "sigma", "allow_unstable", the eq. 42 "sigma_bound".
  std::function<DerivedValues(const std::any& params, double period_s)> derived;
  // Where the row comes from: "built-in", or the path of the plugin that registered it (set
  // by the registry).
  std::string origin;

  const std::string& name() const { return section.name; }
};

// The row of a controller class C with parameter struct P; check and derived may be nullptr.
template <class C, class P>
ControllerEntry ControllerRow(std::string name, std::string summary,
                              std::string (*check)(const P&, const SectionContext&),
                              DerivedValues (*derived)(const P&, double)) {
  ControllerEntry e;
  e.section = SectionOf<P>(std::move(name), std::move(summary), check);
  e.make = [](const std::any& p, double period_s) -> std::unique_ptr<Controller> {
    return std::make_unique<C>(std::any_cast<const P&>(p), period_s);
  };
  if (derived)
    e.derived = [derived](const std::any& p, double period_s) {
      return derived(std::any_cast<const P&>(p), period_s);
    };
  return e;
}

// Every row, the built-in ones first, then those registered at run time in their order: a
// snapshot, safe to take while another thread registers.
std::vector<ControllerEntry> ControllerRegistry();
// The row called name, or nullptr. Rows are never removed, so the pointer stays valid; safe to
// call from several threads, also during a registration.
const ControllerEntry* FindController(const std::string& name);

// Adds rows at run time (all or none), their origin set to `origin`. Throws InputError, naming
// origin, for an empty name, a missing factory or binder, or a name that is already registered
// (or given twice). A row without `derived` reports nothing beyond its parameters.
void RegisterControllers(std::vector<ControllerEntry> rows, const std::string& origin);
// Counts the successful RegisterControllers calls: tables built from the registry (the
// scenario schema) rebuild when it changes.
std::uint64_t ControllerRegistryGeneration();

}  // namespace fb
