#include "control/registry.h"

#include "control/ahi.h"
#include "control/dahi.h"
#include "control/hi.h"

namespace fb {
namespace {

std::map<std::string, double> ImpedanceDerived(const ParamValues& v, double period_s) {
  const double m = v.Num("m_d_kg"), b = v.Num("b_d_N_s_per_m");
  return {{"sigma_bound", SigmaStabilityBound(m, b, period_s)},
          {"b_d_T_over_m_d", b * period_s / m}};
}

// The σ (AHI) or σ_max (DAHI) used, beside the bound.
std::map<std::string, double> AhiDerived(const ParamValues& v, double period_s) {
  auto d = ImpedanceDerived(v, period_s);
  d["sigma"] = v.Num("sigma");
  return d;
}
std::map<std::string, double> DahiDerived(const ParamValues& v, double period_s) {
  auto d = ImpedanceDerived(v, period_s);
  d["sigma_max"] = v.Num("sigma_max");
  return d;
}

}  // namespace

const std::vector<ControllerEntry>& ControllerRegistry() {
  static const std::vector<ControllerEntry> kRows = {
      {"hi", "hybrid impedance, σ = 0 (paper eq. 10-11)", HiParamTable, MakeHi, CheckImpedance,
       ImpedanceDerived},
      {"ahi", "adaptive hybrid impedance, constant σ (Jung/Hsia/Bonitz; paper eq. 12-13)",
       AhiParamTable, MakeAhi, CheckAhi, AhiDerived},
      {"dahi", "dynamic adaptive hybrid impedance, σ from |Δf| and |Δf'| (paper eq. 29)",
       DahiParamTable, MakeDahi, CheckDahi, DahiDerived},
  };
  return kRows;
}

const ControllerEntry* FindController(const std::string& name) {
  for (const ControllerEntry& e : ControllerRegistry())
    if (e.name == name) return &e;
  return nullptr;
}

const Preset* FindPreset(const std::string& name, const std::string& controller,
                         const std::string& mode) {
  for (const Preset& p : PresetTable())
    if (p.name == name && p.controller == controller && (p.mode.empty() || p.mode == mode))
      return &p;
  return nullptr;
}

}  // namespace fb
