// Hybrid impedance control (HI, paper eq. 10-11): the impedance law with σ = 0.
#pragma once

#include <string>

#include "control/impedance.h"

namespace fb {

struct HiParams : ImpedanceParams {};

class HiController final : public ImpedanceController {
 public:
  HiController(const HiParams& p, double period_s) : ImpedanceController(p, period_s) {}

 protected:
  double Sigma(double, double) const noexcept override { return 0.0; }
};

inline std::string CheckHi(const HiParams& p, const SectionContext& cx) {
  return CheckImpedance(p, cx.period_s);
}

}  // namespace fb
