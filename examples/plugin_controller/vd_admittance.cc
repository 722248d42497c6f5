// An example controller plugin: variable-damping admittance along z,
//
//   m_d ë + b_k ė = Δf,   b_k = min(b_0 + γ |Δf'_k|, b_max),   z_c = z_d + e,
//
// the damping rising on fast force changes (the impact at contact) and falling back to b_0
// while tracking. Built against forcebench's installed headers and loaded with
// `forcebench --plugin libvd_admittance.so ...`; forcebench itself is not changed.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "control/plugin.h"

namespace {

struct VdParams {
  double m_d_kg = 1.0;
  double b0_N_s_per_m = 200.0;
  double b_max_N_s_per_m = 300.0;
  double gamma_s2_per_m = 0.1;  // damping added per N/s of |Δf'| [N s/m per N/s]

  template <class V>
  void Visit(V& v) {
    v(m_d_kg, fb::Positive("m_d_kg", "admittance mass m_d [N s^2/m]"));
    v(b0_N_s_per_m, fb::Positive("b0_N_s_per_m", "damping b_0 at a steady force [N s/m]"));
    v(b_max_N_s_per_m, fb::Positive("b_max_N_s_per_m", "upper limit of the damping [N s/m]"));
    v(gamma_s2_per_m,
      fb::NonNegative("gamma_s2_per_m", "damping added per N/s of |Δf'| [N s/m per N/s]"));
  }
};

// The explicit integration below needs b T / m_d < 2 for every damping it can use.
std::string CheckVd(const VdParams& p, const fb::SectionContext& cx) {
  if (p.b_max_N_s_per_m < p.b0_N_s_per_m) return "b_max_N_s_per_m: below b0_N_s_per_m";
  const double r = p.b_max_N_s_per_m * cx.period_s / p.m_d_kg;
  if (r >= 2.0) {
    std::ostringstream os;
    os << "b_max_N_s_per_m: b_max T / m_d = " << r << " breaks the explicit-Euler limit 2";
    return os.str();
  }
  return "";
}

fb::DerivedValues VdDerived(const VdParams& p, double period_s) {
  return {{"b_max_T_over_m_d", p.b_max_N_s_per_m * period_s / p.m_d_kg}};
}

class VdAdmittance final : public fb::Controller {
 public:
  VdAdmittance(const VdParams& p, double period_s) : p_(p), T_(period_s) { Reset(); }

  void Reset() override {
    s_ = State{};
    telemetry_[0] = telemetry_[1] = 0.0;
  }

  fb::ControlOutput Update(const fb::ControlInput& in) noexcept override {
    if (!std::isfinite(in.f_e_N) || !std::isfinite(in.f_d_N) || !std::isfinite(in.x_d_m) ||
        !std::isfinite(in.z_d_m) || !std::isfinite(in.t_s)) {
      fb::ControlOutput held = s_.last;
      if (s_.first) {  // nothing to hold yet: the reference where it is finite
        held.x_c_m = std::isfinite(in.x_d_m) ? in.x_d_m : 0.0;
        held.z_c_m = std::isfinite(in.z_d_m) ? in.z_d_m : 0.0;
      }
      held.status = fb::ControlStatus::kInputNotFinite;
      return held;
    }
    const double df = in.f_e_N - in.f_d_N;
    const double df_dot = s_.first ? 0.0 : (df - s_.df_prev) / T_;
    State n = s_;
    n.b = std::min(p_.b0_N_s_per_m + p_.gamma_s2_per_m * std::fabs(df_dot), p_.b_max_N_s_per_m);
    n.e_dot = s_.e_dot + (df - n.b * s_.e_dot) / p_.m_d_kg * T_;
    n.e = s_.e + n.e_dot * T_;
    fb::ControlOutput out;
    out.x_c_m = in.x_d_m;
    out.z_c_m = in.z_d_m + n.e;
    if (!std::isfinite(out.z_c_m)) {
      fb::ControlOutput held = s_.last;
      held.status = fb::ControlStatus::kStateNotFinite;
      return held;
    }
    n.df_prev = df;
    n.first = false;
    n.last = out;
    s_ = n;
    telemetry_[0] = s_.b;
    telemetry_[1] = s_.e;
    return out;
  }

  const std::vector<std::string>& TelemetryNames() const override { return names_; }
  const double* Telemetry() const override { return telemetry_; }

 private:
  struct State {
    double e = 0.0, e_dot = 0.0, df_prev = 0.0, b = 0.0;
    bool first = true;
    fb::ControlOutput last;
  };
  VdParams p_;
  double T_;
  State s_;
  std::vector<std::string> names_{"damping_N_s_per_m", "e_m"};
  double telemetry_[2] = {0.0, 0.0};
};

void AddControllers(std::vector<fb::ControllerEntry>& rows) {
  rows.push_back(fb::ControllerRow<VdAdmittance, VdParams>(
      "vd-admittance", "variable-damping admittance, b = min(b_0 + γ|Δf'|, b_max) (example plugin)",
      CheckVd, VdDerived));
}

}  // namespace

FORCEBENCH_PLUGIN(AddControllers)
