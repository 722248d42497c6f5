#include "control/ahi.h"

#include <sstream>

namespace fb {

ParamTable AhiParamTable() {
  ParamTable t = ImpedanceParamRows();
  t.push_back(NumberParam("sigma", 0.01, 0.0, 1.0, "constant update rate σ (eq. 13)"));
  return t;
}

std::unique_ptr<Controller> MakeAhi(const ParamValues& v, double period_s) {
  return std::make_unique<AhiController>(ImpedanceParamsFrom(v, period_s), v.Num("sigma"));
}

std::string CheckSigmaBound(const std::string& key, const ParamValues& v, double period_s) {
  if (v.Bool("allow_unstable")) return "";
  const double bound = SigmaStabilityBound(v.Num("m_d_kg"), v.Num("b_d_N_s_per_m"), period_s);
  const double sigma = v.Num(key);
  if (sigma < bound) return "";
  std::ostringstream os;
  os.precision(3);
  os << key << ": " << sigma << " breaks the stability bound 0 < σ < " << bound
     << " (b_d=" << v.Num("b_d_N_s_per_m") << ", m_d=" << v.Num("m_d_kg") << ", T=" << period_s
     << "); set allow_unstable to run it anyway";
  return os.str();
}

std::string CheckAhi(const ParamValues& v, double period_s) {
  std::string err = CheckImpedance(v, period_s);
  if (err.empty()) err = CheckSigmaBound("sigma", v, period_s);
  return err;
}

}  // namespace fb
