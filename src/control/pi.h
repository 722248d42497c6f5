// Explicit PI force control around the position interface: the baseline industrial force-
// control packages ship (a force loop closed outside a stiff position servo). Not from the
// paper; forcebench runs it beside HI, AHI and DAHI for comparison.
//
//   Δf_k = f_e,k − f_d,k
//   u_k  = K_p Δf_k + I_{k−1} + K_i T Δf_k            the offset the PI law asks for [m]
//   e_k  = u_k clamped to |e_k| <= e_max and |e_k − e_{k−1}| <= v_max T   (the command limit)
//   I_k  = I_{k−1} + K_i T Δf_k + (T / T_t)(e_k − u_k)  back-calculation anti-windup
//   z_c,k = z_d,k + e_k ;  x_c,k = x_d,k
//
// Sign: too little force (Δf < 0) drives e down, so the tool presses harder. While the limit
// holds the command (the approach at v_max, the end of the stroke), the integrator is bled
// towards the command actually sent with time constant T_t, so it does not wind up; with
// T_t = T it is reset to it every tick (e_k = u_k next tick unless the limit still holds).
//
// Tuning (docs/concepts/controllers.md): on a contact of stiffness k behind a position servo that
// reaches each command one period later, f_{k+1} ≈ k (z_s − z_d − e_k); the pure integral loop
// is then Δf_{k+1} = (1 − λ) Δf_k with λ = k K_i T, a first-order response of time constant
// T/λ (stable for λ < 2, for λ < 1 with one more tick of sensor delay, non-oscillating for
// λ <= 1/4). K_i = λ / (k T) for a chosen λ; K_p adds a zero at K_i/K_p, placed on the servo's
// lag (K_p = K_i τ_servo), which a perfect servo does not need. A ramp of the surface at speed
// v leaves a steady force error v / K_i (the loop is type 1 in position, like HI's b_d v).
#pragma once

#include <string>
#include <vector>

#include "control/controller.h"
#include "core/section.h"

namespace fb {

struct PiParams {
  double kp_m_per_N = 0.0;           // K_p, proportional gain [m/N]
  double ki_m_per_N_s = 0.00625;     // K_i, integral gain [m/(N s)]: λ = 0.1 at k = 4000 N/m
  double max_offset_m = 0.05;        // e_max, the stroke about the reference [m]
  double max_speed_m_per_s = 0.2;    // v_max, the command's speed limit [m/s]
  double antiwindup_time_s = 0.004;  // T_t, back-calculation time constant [s], >= T

  template <class V>
  void Visit(V& v) {
    v(kp_m_per_N, NonNegative("kp_m_per_N", "proportional gain K_p on Δf [m/N]"));
    v(ki_m_per_N_s, NonNegative("ki_m_per_N_s",
                                "integral gain K_i on Δf [m/(N s)]; K_i = λ/(k T) on a "
                                "contact of stiffness k, λ = 0.1"));
    v(max_offset_m, Positive("max_offset_m", "command limit: |z_c − z_d| <= e_max [m]"));
    v(max_speed_m_per_s, Positive("max_speed_m_per_s",
                                  "command limit: |z_c speed| <= v_max, the approach speed "
                                  "when the force is missing [m/s]"));
    v(antiwindup_time_s, Positive("antiwindup_time_s",
                                  "back-calculation time constant T_t, at least the control "
                                  "period (T_t = T resets the integrator to the command)"));
  }
};

std::string CheckPi(const PiParams& p, const SectionContext& cx);

// Mutable state; Reset() reassigns it whole.
struct PiState {
  double integral = 0.0;  // I_k [m]
  double e = 0.0;         // e_k, the offset sent [m]
  double u = 0.0;         // u_k, the offset asked for [m]
  bool limited = false;   // the command limit held e_k this tick
  bool first = true;
  ControlOutput last;  // held on bad input
};

class PiController final : public Controller {
 public:
  PiController(const PiParams& p, double period_s);

  void Reset() override;
  ControlOutput Update(const ControlInput& in) noexcept override;
  const std::vector<std::string>& TelemetryNames() const override { return names_; }
  const double* Telemetry() const override { return telemetry_.data(); }

 private:
  PiParams p_;
  double period_s_;
  PiState s_;
  std::vector<std::string> names_;
  std::vector<double> telemetry_;
};

}  // namespace fb
