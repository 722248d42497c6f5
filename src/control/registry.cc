#include "control/registry.h"

#include "control/ahi.h"
#include "control/dahi.h"
#include "control/hi.h"

namespace fb {
namespace {

template <class P>
std::map<std::string, double> Derived(const P& p, double period_s) {
  return ImpedanceDerived(p, period_s);
}

}  // namespace

const std::vector<ControllerEntry>& ControllerRegistry() {
  static const std::vector<ControllerEntry> kRows = {
      ControllerRow<HiController, HiParams>("hi", "hybrid impedance, σ = 0 (paper eq. 10-11)",
                                            CheckHi, Derived<HiParams>),
      ControllerRow<AhiController, AhiParams>(
          "ahi", "adaptive hybrid impedance, constant σ (Jung/Hsia/Bonitz; paper eq. 12-13)",
          CheckAhi, Derived<AhiParams>),
      ControllerRow<DahiController, DahiParams>(
          "dahi", "dynamic adaptive hybrid impedance, σ from |Δf| and |Δf'| (paper eq. 29)",
          CheckDahi, Derived<DahiParams>),
  };
  return kRows;
}

const ControllerEntry* FindController(const std::string& name) {
  for (const ControllerEntry& e : ControllerRegistry())
    if (e.name() == name) return &e;
  return nullptr;
}

}  // namespace fb
