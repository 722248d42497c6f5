// Adaptive hybrid impedance control (AHI, Jung/Hsia/Bonitz; paper eq. 12-13): constant σ.
#pragma once

#include <memory>
#include <string>

#include "control/impedance.h"

namespace fb {

class AhiController final : public ImpedanceController {
 public:
  AhiController(const ImpedanceParams& p, double sigma) : ImpedanceController(p), sigma_(sigma) {}

 protected:
  double Sigma(double, double) const noexcept override { return sigma_; }

 private:
  double sigma_;
};

ParamTable AhiParamTable();
std::unique_ptr<Controller> MakeAhi(const ParamValues& v, double period_s);
std::string CheckAhi(const ParamValues& v, double period_s);

// "<key>: <value> breaks the stability bound 0 < σ < <bound> (b_d=.., T=..)" or "".
std::string CheckSigmaBound(const std::string& key, const ParamValues& v, double period_s);

}  // namespace fb
