#include "control/hi.h"

namespace fb {

ParamTable HiParamTable() { return ImpedanceParamRows(); }

std::unique_ptr<Controller> MakeHi(const ParamValues& v, double period_s) {
  return std::make_unique<HiController>(ImpedanceParamsFrom(v, period_s));
}

}  // namespace fb
