#include "control/dahi.h"

#include <algorithm>
#include <cmath>

namespace fb {
namespace {

// e^x for x >= 0 with the exponent capped so the sum of two terms stays finite (e^700 ~ 1e304).
double GuardedExp(double x) { return std::exp(std::min(x, 700.0)); }

}  // namespace

double DahiSigma(const DahiParams& p, double df, double df_dot) noexcept {
  const double a = std::isfinite(df) ? p.alpha_per_N * std::fabs(df) : 700.0;
  const double b = std::isfinite(df_dot) ? p.beta_s_per_N * std::fabs(df_dot) : 700.0;
  const double denom = p.mode == DahiMode::kExp ? GuardedExp(a) + GuardedExp(b) + p.U : a + b + p.U;
  if (!(denom > 0.0)) return p.sigma_max;  // α|Δf| + β|Δf'| + U = 0: the cap applies
  return std::clamp(1.0 / denom, 0.0, p.sigma_max);
}

std::string CheckDahi(const DahiParams& p, const SectionContext& cx) {
  std::string err = CheckImpedance(p, cx.period_s);
  if (err.empty()) err = CheckSigmaBound("sigma_max", p.sigma_max, p, cx.period_s);
  return err;
}

}  // namespace fb
