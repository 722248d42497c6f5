// Adaptive hybrid impedance control (AHI, Jung/Hsia/Bonitz; paper eq. 12-13): constant σ.
#pragma once

#include <memory>
#include <string>

#include "control/impedance.h"

namespace fb {

struct AhiParams : ImpedanceParams {
  double sigma = 0.01;

  template <class V>
  void Visit(V& v) {
    ImpedanceParams::Visit(v);
    v(sigma, Number("sigma", 0.0, 1.0, "constant update rate σ (eq. 13)"));
  }
};

class AhiController final : public ImpedanceController {
 public:
  AhiController(const AhiParams& p, double period_s)
      : ImpedanceController(p, period_s), sigma_(p.sigma) {}

 protected:
  double Sigma(double, double) const noexcept override { return sigma_; }

 private:
  double sigma_;
};

std::string CheckAhi(const AhiParams& p, const SectionContext& cx);

}  // namespace fb
