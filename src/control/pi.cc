#include "control/pi.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fb {

std::string CheckPi(const PiParams& p, const SectionContext& cx) {
  if (p.antiwindup_time_s < cx.period_s) {
    std::ostringstream os;
    os << "antiwindup_time_s: " << p.antiwindup_time_s << " is below the control period "
       << cx.period_s << " s; the back-calculation would overshoot the command (T/T_t > 1)";
    return os.str();
  }
  if (p.kp_m_per_N == 0.0 && p.ki_m_per_N_s == 0.0)
    return "ki_m_per_N_s: K_p and K_i are both 0; the controller would never move the tool";
  return "";
}

PiController::PiController(const PiParams& p, double period_s)
    : p_(p), period_s_(period_s), names_{"e_m", "integral_m", "u_m", "limit_active"} {
  telemetry_.assign(names_.size(), 0.0);
  Reset();
}

void PiController::Reset() {
  s_ = PiState{};
  std::fill(telemetry_.begin(), telemetry_.end(), 0.0);
}

ControlOutput PiController::Update(const ControlInput& in) noexcept {
  ControlOutput held;
  if (HoldOnNonFiniteInput(in, s_.last, s_.first, &held)) return held;
  const double T = period_s_;
  const double df = in.f_e_N - in.f_d_N;
  PiState next = s_;
  const double step = p_.ki_m_per_N_s * T * df;
  next.u = p_.kp_m_per_N * df + s_.integral + step;
  // The command limit: the stroke about the reference, then the speed from the last offset.
  const double dmax = p_.max_speed_m_per_s * T;
  next.e = std::clamp(next.u, -p_.max_offset_m, p_.max_offset_m);
  next.e = std::clamp(next.e, s_.e - dmax, s_.e + dmax);
  next.limited = next.e != next.u;
  next.integral = s_.integral + step + (T / p_.antiwindup_time_s) * (next.e - next.u);
  ControlOutput out;
  out.x_c_m = in.x_d_m;
  out.z_c_m = in.z_d_m + next.e;
  if (!std::isfinite(next.e) || !std::isfinite(next.integral) || !std::isfinite(out.z_c_m)) {
    ControlOutput held = s_.last;
    held.status = ControlStatus::kStateNotFinite;
    return held;
  }
  next.first = false;
  next.last = out;
  s_ = next;
  telemetry_[0] = s_.e;
  telemetry_[1] = s_.integral;
  telemetry_[2] = s_.u;
  telemetry_[3] = s_.limited ? 1.0 : 0.0;
  return out;
}

}  // namespace fb
