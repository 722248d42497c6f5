#include "control/impedance.h"

#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

namespace fb {

double SigmaStabilityBound(double m_d, double b_d, double period_s) {
  return b_d * period_s / (m_d + b_d * period_s);
}

std::string CheckImpedance(const ImpedanceParams& p, double period_s) {
  if (p.allow_unstable || p.zoh()) return "";
  const double ratio = p.b_d_N_s_per_m * period_s / p.m_d_kg;
  if (ratio >= 2.0) {
    std::ostringstream os;
    os << "b_d_N_s_per_m: b_d*T/m_d = " << ratio
       << " breaks the explicit-Euler limit b_d*T/m_d < 2 (m_d=" << p.m_d_kg << ", T=" << period_s
       << "); lower b_d, raise m_d, use discretization \"zoh\" or set allow_unstable";
    return os.str();
  }
  return "";
}

std::string CheckSigmaBound(const std::string& key, double sigma, const ImpedanceParams& p,
                            double period_s) {
  if (p.allow_unstable) return "";
  const double bound = SigmaStabilityBound(p.m_d_kg, p.b_d_N_s_per_m, period_s);
  if (sigma < bound) return "";
  std::ostringstream os;
  os.precision(3);
  os << key << ": " << sigma << " breaks the stability bound 0 < σ < " << bound
     << " (b_d=" << p.b_d_N_s_per_m << ", m_d=" << p.m_d_kg << ", T=" << period_s
     << "); set allow_unstable to run it anyway";
  return os.str();
}

DerivedValues ImpedanceDerived(const ImpedanceParams& p, double period_s) {
  return {{"sigma_bound", SigmaStabilityBound(p.m_d_kg, p.b_d_N_s_per_m, period_s)},
          {"b_d_T_over_m_d", p.b_d_N_s_per_m * period_s / p.m_d_kg},
          {"allow_unstable", p.allow_unstable}};
}

ImpedanceController::ImpedanceController(const ImpedanceParams& p, double period_s)
    : p_(p),
      period_s_(period_s),
      zoh_(p.zoh()),
      names_{"sigma", "rho_m_per_s", "e_m", "e_dot_m_per_s", "df_dot_N_per_s"} {
  telemetry_.assign(names_.size(), 0.0);
  // Exact discretization of m ë + b ė + k e = u with u held over one period: the matrix
  // exponential of the augmented system [[A, B], [0, 0]] * T.
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();
  aug(0, 1) = 1.0;
  aug(1, 0) = -p_.k_d_N_per_m / p_.m_d_kg;
  aug(1, 1) = -p_.b_d_N_s_per_m / p_.m_d_kg;
  aug(1, 2) = 1.0 / p_.m_d_kg;
  const Eigen::Matrix3d phi = (aug * period_s_).exp();
  ad_ = phi.topLeftCorner<2, 2>();
  bd_ = phi.topRightCorner<2, 1>();
  Reset();
}

void ImpedanceController::Reset() {
  s_ = ImpedanceState{};
  std::fill(telemetry_.begin(), telemetry_.end(), 0.0);
}

ControlOutput ImpedanceController::Update(const ControlInput& in) noexcept {
  ControlOutput held;
  if (HoldOnNonFiniteInput(in, s_.last, s_.first, &held)) return held;
  const double T = period_s_;
  const double m_d = p_.m_d_kg, b_d = p_.b_d_N_s_per_m, k_d = p_.k_d_N_per_m;
  const double df = in.f_e_N - in.f_d_N;
  ImpedanceState next = s_;
  next.df_dot = s_.first ? 0.0 : (df - s_.df_prev) / T;
  next.sigma = Sigma(df, next.df_dot);
  // ρ_k = ρ_{k-1} + σ_k (f_d,k-1 − f_e,k-1) / b_d   (ρ_0 = 0, eq. 13)
  if (!s_.first) next.rho = s_.rho + next.sigma * (s_.fd_prev - s_.fe_prev) / b_d;
  if (zoh_) {
    const double u = df - b_d * next.rho;
    const Eigen::Vector2d x = ad_ * Eigen::Vector2d(s_.e, s_.e_dot) + bd_ * u;
    next.e = x(0);
    next.e_dot = x(1);
  } else {
    const double e_ddot = (df - b_d * (s_.e_dot + next.rho) - k_d * s_.e) / m_d;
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
