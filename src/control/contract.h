// The controller contract (docs/concepts/controllers.md), one set of checks for every controller,
// built in or from a plugin: tests/controller_contract_test.cc and `forcebench check-controller`
// both run it. Builds from its declared defaults, reset gives identical outputs (determinism),
// finite in -> finite out, a non-finite input holds the last command and flags it, nothing throws,
// the sign convention holds, and Update() allocates nothing (where the caller can count
// allocations).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "control/registry.h"

namespace fb {

struct ContractOptions {
  double period_s = 0.004;  // control period T the controller is built for
  // The number of heap allocations so far on this thread (a counting operator new of the
  // program's). Empty: update_allocates_nothing is reported as skipped.
  std::function<long()> allocations;
};

struct ContractResult {
  std::string check;  // one of ContractCheckNames()
  bool passed = false;
  bool skipped = false;  // not measurable here (counts as passed)
  std::string detail;    // why it failed (or was skipped); "" when passed
};

// The checks in the order they run.
const std::vector<std::string>& ContractCheckNames();

// One check on entry's controller, built from its declared defaults. Never throws: an
// exception from the controller is a failed check naming it.
ContractResult RunContractCheck(const ControllerEntry& entry, const std::string& check,
                                const ContractOptions& opt = {});

// Every check, in order.
std::vector<ContractResult> RunContract(const ControllerEntry& entry,
                                        const ContractOptions& opt = {});

}  // namespace fb
