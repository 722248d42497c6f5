#include "control/impedance.h"

#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

namespace fb {

ParamTable ImpedanceParamRows() {
  return {
      PositiveParam("m_d_kg", 1.0, "desired impedance mass m_d [N s^2/m]"),
      PositiveParam("b_d_N_s_per_m", 200.0, "desired impedance damping b_d [N s/m]"),
      NonNegativeParam("k_d_N_per_m", 0.0, "desired impedance stiffness k_d [N/m] (eq. 9-10)"),
      ChoiceParam("discretization", {"explicit", "zoh"}, "explicit",
                  "explicit: the paper's double integral (Fig. 7); zoh: exact zero-order hold"),
      BoolParam("allow_unstable", false,
                "accept parameters beyond the stability bounds (eq. 42, explicit-Euler limit)"),
  };
}

ImpedanceParams ImpedanceParamsFrom(const ParamValues& v, double period_s) {
  ImpedanceParams p;
  p.m_d = v.Num("m_d_kg");
  p.b_d = v.Num("b_d_N_s_per_m");
  p.k_d = v.Num("k_d_N_per_m");
  p.period_s = period_s;
  p.zoh = v.Choice("discretization") == "zoh";
  return p;
}

double SigmaStabilityBound(double m_d, double b_d, double period_s) {
  return b_d * period_s / (m_d + b_d * period_s);
}

std::string CheckImpedance(const ParamValues& v, double period_s) {
  if (v.Bool("allow_unstable") || v.Choice("discretization") == "zoh") return "";
  const double ratio = v.Num("b_d_N_s_per_m") * period_s / v.Num("m_d_kg");
  if (ratio >= 2.0) {
    std::ostringstream os;
    os << "b_d_N_s_per_m: b_d*T/m_d = " << ratio
       << " breaks the explicit-Euler limit b_d*T/m_d < 2 (m_d=" << v.Num("m_d_kg")
       << ", T=" << period_s
       << "); lower b_d, raise m_d, use discretization \"zoh\" or set allow_unstable";
    return os.str();
  }
  return "";
}

ImpedanceController::ImpedanceController(const ImpedanceParams& p)
    : p_(p), names_{"sigma", "rho_m_per_s", "e_m", "e_dot_m_per_s", "df_dot_N_per_s"} {
  telemetry_.assign(names_.size(), 0.0);
  // Exact discretization of m ë + b ė + k e = u with u held over one period: the matrix
  // exponential of the augmented system [[A, B], [0, 0]] * T.
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();
  aug(0, 1) = 1.0;
  aug(1, 0) = -p_.k_d / p_.m_d;
  aug(1, 1) = -p_.b_d / p_.m_d;
  aug(1, 2) = 1.0 / p_.m_d;
  const Eigen::Matrix3d phi = (aug * p_.period_s).exp();
  ad_ = phi.topLeftCorner<2, 2>();
  bd_ = phi.topRightCorner<2, 1>();
  Reset();
}

void ImpedanceController::Reset() {
  s_ = ImpedanceState{};
  std::fill(telemetry_.begin(), telemetry_.end(), 0.0);
}

ControlOutput ImpedanceController::Update(const ControlInput& in) noexcept {
  if (!std::isfinite(in.t_s) || !std::isfinite(in.f_e_N) || !std::isfinite(in.f_d_N) ||
      !std::isfinite(in.x_d_m) || !std::isfinite(in.z_d_m)) {
    ControlOutput held = s_.last;
    if (s_.first) {  // nothing to hold yet: the reference where it is finite
      held.x_c_m = std::isfinite(in.x_d_m) ? in.x_d_m : 0.0;
      held.z_c_m = std::isfinite(in.z_d_m) ? in.z_d_m : 0.0;
    }
    held.status = ControlStatus::kInputNotFinite;
    return held;
  }
  const double T = p_.period_s;
  const double df = in.f_e_N - in.f_d_N;
  ImpedanceState next = s_;
  next.df_dot = s_.first ? 0.0 : (df - s_.df_prev) / T;
  next.sigma = Sigma(df, next.df_dot);
  // ρ_k = ρ_{k-1} + σ_k (f_d,k-1 − f_e,k-1) / b_d   (ρ_0 = 0, eq. 13)
  if (!s_.first) next.rho = s_.rho + next.sigma * (s_.fd_prev - s_.fe_prev) / p_.b_d;
  if (p_.zoh) {
    const double u = df - p_.b_d * next.rho;
    const Eigen::Vector2d x = ad_ * Eigen::Vector2d(s_.e, s_.e_dot) + bd_ * u;
    next.e = x(0);
    next.e_dot = x(1);
  } else {
    const double e_ddot = (df - p_.b_d * (s_.e_dot + next.rho) - p_.k_d * s_.e) / p_.m_d;
    next.e_dot = s_.e_dot + e_ddot * T;
    next.e = s_.e + next.e_dot * T;
  }
  ControlOutput out;
  out.x_c_m = in.x_d_m;
  out.z_c_m = in.z_d_m + next.e;
  if (!std::isfinite(next.e) || !std::isfinite(next.e_dot) || !std::isfinite(next.rho)) {
    ControlOutput held = s_.last;
    held.status = ControlStatus::kStateNotFinite;
    return held;
  }
  next.df_prev = df;
  next.fd_prev = in.f_d_N;
  next.fe_prev = in.f_e_N;
  next.first = false;
  next.last = out;
  s_ = next;
  telemetry_[0] = s_.sigma;
  telemetry_[1] = s_.rho;
  telemetry_[2] = s_.e;
  telemetry_[3] = s_.e_dot;
  telemetry_[4] = s_.df_dot;
  return out;
}

}  // namespace fb
