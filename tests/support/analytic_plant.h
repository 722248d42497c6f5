// An analytic spring environment for control-law tests (no MuJoCo): ideal position tracking,
// f_e = k_e (z_e − z_c) while in contact, 0 otherwise.
#pragma once

#include <algorithm>
#include <functional>

#include "control/controller.h"

namespace fb::test {

struct SpringWorld {
  double k_e = 4000.0;                // [N/m]
  std::function<double(double)> z_e;  // surface height at t [m]
  double Force(double z_c, double t) const { return std::max(0.0, k_e * (z_e(t) - z_c)); }
};

// Runs ctrl for n ticks from a start command z0 against the world; returns the force error
// f_e − f_d at the last tick. The force seen at tick k is produced by the command of tick k−1.
inline double RunAnalytic(Controller& ctrl, const SpringWorld& w, double f_d, double z_d,
                          double period_s, long n, double* last_force = nullptr) {
  ctrl.Reset();
  double z_c = z_d;
  double f = 0.0;
  for (long k = 0; k < n; ++k) {
    const double t = k * period_s;
    f = w.Force(z_c, t);
    ControlInput in;
    in.t_s = t;
    in.f_e_N = f;
    in.f_d_N = f_d;
    in.z_d_m = z_d;
    z_c = ctrl.Update(in).z_c_m;
  }
  if (last_force) *last_force = f;
  return f - f_d;
}

}  // namespace fb::test
