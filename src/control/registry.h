// The controller registry: one table row per controller, holding its name, parameter
// declaration (its params struct's Visit), factory, cross-field check and derived values.
// Adding a controller is one new .h/.cc pair plus one row in registry.cc.
#pragma once

#include <any>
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

  const std::string& name() const { return section.name; }
};

// The row of a controller class C with parameter struct P.
template <class C, class P>
ControllerEntry ControllerRow(std::string name, std::string summary,
                              std::string (*check)(const P&, const SectionContext&),
                              DerivedValues (*derived)(const P&, double)) {
  ControllerEntry e;
  e.section = SectionOf<P>(std::move(name), std::move(summary), check);
  e.make = [](const std::any& p, double period_s) -> std::unique_ptr<Controller> {
    return std::make_unique<C>(std::any_cast<const P&>(p), period_s);
  };
  e.derived = [derived](const std::any& p, double period_s) {
    return derived(std::any_cast<const P&>(p), period_s);
  };
  return e;
}

const std::vector<ControllerEntry>& ControllerRegistry();
const ControllerEntry* FindController(const std::string& name);

}  // namespace fb
