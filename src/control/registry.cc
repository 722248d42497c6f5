#include "control/registry.h"

#include "control/ahi.h"
#include "control/dahi.h"
#include "control/hi.h"

namespace fb {
namespace {

DerivedValues HiDerived(const HiParams& p, double period_s) {
  return ImpedanceDerived(p, period_s);
}

// The σ (AHI) or σ_max (DAHI) used, beside the bound.
DerivedValues AhiDerived(const AhiParams& p, double period_s) {
  DerivedValues d = ImpedanceDerived(p, period_s);
  d["sigma"] = p.sigma;
  return d;
}
DerivedValues DahiDerived(const DahiParams& p, double period_s) {
  DerivedValues d = ImpedanceDerived(p, period_s);
  d["sigma_max"] = p.sigma_max;
  return d;
}

}  // namespace

const std::vector<ControllerEntry>& ControllerRegistry() {
  static const std::vector<ControllerEntry> kRows = {
      ControllerRow<HiController, HiParams>("hi", "hybrid impedance, σ = 0 (paper eq. 10-11)",
                                            CheckHi, HiDerived),
      ControllerRow<AhiController, AhiParams>(
          "ahi", "adaptive hybrid impedance, constant σ (Jung/Hsia/Bonitz; paper eq. 12-13)",
          CheckAhi, AhiDerived),
      ControllerRow<DahiController, DahiParams>(
          "dahi", "dynamic adaptive hybrid impedance, σ from |Δf| and |Δf'| (paper eq. 29)",
          CheckDahi, DahiDerived),
  };
  return kRows;
}

const ControllerEntry* FindController(const std::string& name) {
  for (const ControllerEntry& e : ControllerRegistry())
    if (e.name() == name) return &e;
  return nullptr;
}

}  // namespace fb
