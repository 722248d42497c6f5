#include "control/ahi.h"

namespace fb {

std::string CheckAhi(const AhiParams& p, const SectionContext& cx) {
  std::string err = CheckImpedance(p, cx.period_s);
  if (err.empty()) err = CheckSigmaBound("sigma", p.sigma, p, cx.period_s);
  return err;
}

}  // namespace fb
