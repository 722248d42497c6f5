// The impedance law along z shared by HI, AHI and DAHI (paper eq. 12-13, Fig. 7).
// The three controllers differ only in how they choose the update rate sigma each tick.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "control/controller.h"
#include "core/section.h"

namespace fb {

// Parameters common to every impedance-family controller (paper eq. 9-13).
struct ImpedanceParams {
  double m_d_kg = 1.0;           // desired mass m_d [N s^2/m]
  double b_d_N_s_per_m = 200.0;  // desired damping b_d
  double k_d_N_per_m = 0.0;      // desired stiffness k_d
  std::string discretization = "explicit";
  bool allow_unstable = false;

  // Exact zero-order-hold integration instead of the paper's explicit form.
  bool zoh() const { return discretization == "zoh"; }

  template <class V>
  void Visit(V& v) {
    v(m_d_kg, Positive("m_d_kg", "desired impedance mass m_d [N s^2/m]"));
    v(b_d_N_s_per_m, Positive("b_d_N_s_per_m", "desired impedance damping b_d [N s/m]"));
    v(k_d_N_per_m, NonNegative("k_d_N_per_m", "desired impedance stiffness k_d [N/m] (eq. 9-10)"));
    v(discretization,
      Choice("discretization", {"explicit", "zoh"},
             "explicit: the paper's double integral (Fig. 7); zoh: exact zero-order hold"));
    v(allow_unstable,
      Flag("allow_unstable",
           "accept parameters beyond the stability bounds (eq. 42, explicit-Euler limit)"));
  }
};

// The eq. 42 bound on sigma: 0 < sigma < b_d T / (m_d + b_d T).
double SigmaStabilityBound(double m_d, double b_d, double period_s);

// Checks shared by the family, naming the offending key: b_d T / m_d < 2 for the explicit
// form (the explicit-Euler limit), unless allow_unstable. Returns "" when fine, else
// "<key>: <message>".
std::string CheckImpedance(const ImpedanceParams& p, double period_s);
// "<key>: <value> breaks the stability bound 0 < σ < <bound> (b_d=.., T=..)" or "".
std::string CheckSigmaBound(const std::string& key, double sigma, const ImpedanceParams& p,
                            double period_s);

// allow_unstable, the eq. 42 bound and b_d T / m_d.
DerivedValues ImpedanceDerived(const ImpedanceParams& p, double period_s);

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
  ImpedanceController(const ImpedanceParams& p, double period_s);

  void Reset() override;
  ControlOutput Update(const ControlInput& in) noexcept override;
  const std::vector<std::string>& TelemetryNames() const override { return names_; }
  const double* Telemetry() const override { return telemetry_.data(); }

 protected:
  // σ_k from the current force error Δf_k [N] and its rate Δf'_k [N/s].
  virtual double Sigma(double df, double df_dot) const noexcept = 0;

 private:
  ImpedanceParams p_;
  double period_s_;
  bool zoh_;
  Eigen::Matrix2d ad_;  // ZOH transition of (e, ė)
  Eigen::Vector2d bd_;  // ZOH input column
  ImpedanceState s_;
  std::vector<std::string> names_;
  std::vector<double> telemetry_;
};

}  // namespace fb
