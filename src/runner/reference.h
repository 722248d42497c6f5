// The task's reference signals (SPEC §5): the desired force f_d(t) and the reference x(t)
// along the path. Contact stage: x held at the start; tracking stage: x moves at the path speed.
#pragma once

#include "core/params.h"

namespace fb {

struct TaskReference {
  double force_N = 30.0;
  bool ramp = false;
  double ramp_s = 0.5;
  double start_x_m = 0.0;
  double tracking_start_s = 1.0;
  double speed_m_per_s = 0.05;

  double ForceAt(double t_s) const {
    if (!ramp || ramp_s <= 0.0 || t_s >= ramp_s) return force_N;
    return force_N * t_s / ramp_s;
  }
  double XAt(double t_s) const {
    return t_s <= tracking_start_s ? start_x_m
                                   : start_x_m + speed_m_per_s * (t_s - tracking_start_s);
  }
  double SpeedAt(double t_s) const { return t_s < tracking_start_s ? 0.0 : speed_m_per_s; }
};

inline TaskReference TaskReferenceFrom(const ParamValues& task) {
  TaskReference r;
  r.force_N = task.Num("force_N");
  r.ramp = task.Choice("force_profile") == "ramp";
  r.ramp_s = task.Num("force_ramp_s");
  r.start_x_m = task.Num("path_start_x_m");
  r.tracking_start_s = task.Num("tracking_start_s");
  r.speed_m_per_s = task.Num("path_speed_m_per_s");
  return r;
}

}  // namespace fb
