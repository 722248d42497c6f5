#include "control/dahi.h"

#include <algorithm>
#include <cmath>

#include "control/ahi.h"

namespace fb {
namespace {

// e^x for x >= 0 with the exponent capped so the sum of two terms stays finite (e^700 ~ 1e304).
double GuardedExp(double x) { return std::exp(std::min(x, 700.0)); }

}  // namespace

double DahiSigma(const DahiParams& p, double df, double df_dot) noexcept {
  const double a = std::isfinite(df) ? p.alpha_per_N * std::fabs(df) : 700.0;
  const double b = std::isfinite(df_dot) ? p.beta_s_per_N * std::fabs(df_dot) : 700.0;
  const double denom = p.exp_mode ? GuardedExp(a) + GuardedExp(b) + p.u : a + b + p.u;
  if (!(denom > 0.0)) return p.sigma_max;  // α|Δf| + β|Δf'| + U = 0: the cap applies
  return std::clamp(1.0 / denom, 0.0, p.sigma_max);
}

ParamTable DahiParamTable() {
  ParamTable t = ImpedanceParamRows();
  t.push_back(ChoiceParam("mode", {"recip", "exp"}, "exp", "σ law of eq. 29"));
  t.push_back(NonNegativeParam("alpha_per_N", 0.2, "α, weight of |Δf| [1/N]"));
  t.push_back(NonNegativeParam("beta_s_per_N", 0.01, "β, weight of |Δf'| [s/N]"));
  t.push_back(NonNegativeParam("U", 2.25, "U_limit, constant in the denominator of eq. 29"));
  t.push_back(NumberParam("sigma_max", 0.05, 0.0, 1.0, "upper cap on σ"));
  return t;
}

std::unique_ptr<Controller> MakeDahi(const ParamValues& v, double period_s) {
  DahiParams d;
  d.exp_mode = v.Choice("mode") == "exp";
  d.alpha_per_N = v.Num("alpha_per_N");
  d.beta_s_per_N = v.Num("beta_s_per_N");
  d.u = v.Num("U");
  d.sigma_max = v.Num("sigma_max");
  return std::make_unique<DahiController>(ImpedanceParamsFrom(v, period_s), d);
}

std::string CheckDahi(const ParamValues& v, double period_s) {
  std::string err = CheckImpedance(v, period_s);
  if (err.empty()) err = CheckSigmaBound("sigma_max", v, period_s);
  return err;
}

}  // namespace fb
