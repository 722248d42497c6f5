// Hybrid impedance control (HI, paper eq. 10-11): the impedance law with σ = 0.
#pragma once

#include <memory>

#include "control/impedance.h"

namespace fb {

class HiController final : public ImpedanceController {
 public:
  explicit HiController(const ImpedanceParams& p) : ImpedanceController(p) {}

 protected:
  double Sigma(double, double) const noexcept override { return 0.0; }
};

ParamTable HiParamTable();
std::unique_ptr<Controller> MakeHi(const ParamValues& v, double period_s);

}  // namespace fb
