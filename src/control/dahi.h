// Dynamic adaptive hybrid impedance control (DAHI, paper eq. 29): σ recomputed every tick
// from the force error and its rate, then capped at σ_max.
//   recip: σ = 1 / (α|Δf| + β|Δf'| + U)
//   exp:   σ = 1 / (e^{α|Δf|} + e^{β|Δf'|} + U)
#pragma once

#include <memory>
#include <string>

#include "control/impedance.h"

namespace fb {

struct DahiParams {
  bool exp_mode = false;
  double alpha_per_N = 0.0;   // α [1/N]
  double beta_s_per_N = 0.0;  // β [s/N]
  double u = 0.0;             // U (dimensionless)
  double sigma_max = 0.05;
};

// σ for given errors; finite and in [0, σ_max] for every input, including inf/NaN.
double DahiSigma(const DahiParams& p, double df, double df_dot) noexcept;

class DahiController final : public ImpedanceController {
 public:
  DahiController(const ImpedanceParams& p, const DahiParams& d) : ImpedanceController(p), d_(d) {}

 protected:
  double Sigma(double df, double df_dot) const noexcept override {
    return DahiSigma(d_, df, df_dot);
  }

 private:
  DahiParams d_;
};

ParamTable DahiParamTable();
std::unique_ptr<Controller> MakeDahi(const ParamValues& v, double period_s);
std::string CheckDahi(const ParamValues& v, double period_s);

}  // namespace fb
