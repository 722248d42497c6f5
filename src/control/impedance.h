// The impedance law along z shared by HI, AHI and DAHI (SPEC §3, paper eq. 12-13, Fig. 7).
// The three controllers differ only in how they choose the update rate sigma each tick.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/controller.h"
#include "core/params.h"

namespace fb {

struct ImpedanceParams {
  double m_d = 1.0;    // desired mass [N s^2/m]
  double b_d = 200.0;  // desired damping [N s/m]
  double k_d = 0.0;    // desired stiffness [N/m]
  double period_s = 0.004;
  bool zoh = false;  // exact zero-order-hold integration instead of the paper's explicit form
};

// Rows common to every impedance-family controller.
ParamTable ImpedanceParamRows();
ImpedanceParams ImpedanceParamsFrom(const ParamValues& v, double period_s);

// The eq. 42 bound on sigma: 0 < sigma < b_d T / (m_d + b_d T).
double SigmaStabilityBound(double m_d, double b_d, double period_s);

// Checks shared by the family, naming the offending key: b_d T / m_d < 2 for the explicit
// form (the explicit-Euler limit), unless allow_unstable. Returns "" when fine, else
// "<key>: <message>".
std::string CheckImpedance(const ParamValues& v, double period_s);

// Mutable state of the law; Reset() reassigns it whole.
struct ImpedanceState {
  double df_prev = 0.0;  // Δf_{k-1} [N]
  double fd_prev = 0.0;  // f_d,k-1 [N]
  double fe_prev = 0.0;  // f_e,k-1 [N]
  double e = 0.0;        // position offset e_k [m]
  double e_dot = 0.0;    // [m/s]
  double rho = 0.0;      // adaptive term ρ_k [m/s]
  double sigma = 0.0;    // σ_k used this tick
  double df_dot = 0.0;   // Δf'_k [N/s]
  bool first = true;
  ControlOutput last;  // held on bad input
};

// Base class doing the bookkeeping; subclasses implement Sigma().
class ImpedanceController : public Controller {
 public:
  explicit ImpedanceController(const ImpedanceParams& p);

  void Reset() override;
  ControlOutput Update(const ControlInput& in) noexcept override;
  const std::vector<std::string>& TelemetryNames() const override { return names_; }
  const double* Telemetry() const override { return telemetry_.data(); }

 protected:
  // σ_k from the current force error Δf_k [N] and its rate Δf'_k [N/s].
  virtual double Sigma(double df, double df_dot) const noexcept = 0;

 private:
  ImpedanceParams p_;
  Eigen::Matrix2d ad_;  // ZOH transition of (e, ė)
  Eigen::Vector2d bd_;  // ZOH input column
  ImpedanceState s_;
  std::vector<std::string> names_;
  std::vector<double> telemetry_;
};

}  // namespace fb
