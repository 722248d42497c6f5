// Dynamic adaptive hybrid impedance control (DAHI, paper eq. 29): σ recomputed every tick
// from the force error and its rate, then capped at σ_max.
//   recip: σ = 1 / (α|Δf| + β|Δf'| + U)
//   exp:   σ = 1 / (e^{α|Δf|} + e^{β|Δf'|} + U)
#pragma once

#include <memory>
#include <string>

#include "control/impedance.h"

namespace fb {

enum class DahiMode { kRecip, kExp };

struct DahiParams : ImpedanceParams {
  DahiMode mode = DahiMode::kExp;
  double alpha_per_N = 0.2;    // α [1/N]
  double beta_s_per_N = 0.01;  // β [s/N]
  double U = 2.25;             // U (dimensionless)
  double sigma_max = 0.05;

  template <class V>
  void Visit(V& v) {
    ImpedanceParams::Visit(v);
    v(mode, ChoiceOf<DahiMode>("mode", {{"recip", DahiMode::kRecip}, {"exp", DahiMode::kExp}},
                               "σ law of eq. 29"));
    v(alpha_per_N, NonNegative("alpha_per_N", "α, weight of |Δf| [1/N]"));
    v(beta_s_per_N, NonNegative("beta_s_per_N", "β, weight of |Δf'| [s/N]"));
    v(U, NonNegative("U", "U, the constant in the denominator of eq. 29"));
    v(sigma_max, Number("sigma_max", 0.0, 1.0, "upper cap on σ"));
  }
};

// σ for given errors; finite and in [0, σ_max] for every input, including inf/NaN.
double DahiSigma(const DahiParams& p, double df, double df_dot) noexcept;

class DahiController final : public ImpedanceController {
 public:
  DahiController(const DahiParams& p, double period_s) : ImpedanceController(p, period_s), d_(p) {}

 protected:
  double Sigma(double df, double df_dot) const noexcept override {
    return DahiSigma(d_, df, df_dot);
  }

 private:
  DahiParams d_;
};

std::string CheckDahi(const DahiParams& p, const SectionContext& cx);

}  // namespace fb
