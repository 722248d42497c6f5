// The task's reference signals: the desired force f_d(t) and the reference x(t)
// along the path. Contact stage: x held at the start; tracking stage: x moves at the path speed.
#pragma once

#include "scenario/sections.h"

namespace fb {

struct TaskReference {
  double force_N = 0.0;
  bool ramp = false;
  double ramp_s = 0.0;
  double start_x_m = 0.0;
  double tracking_start_s = 0.0;
  double speed_m_per_s = 0.0;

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

inline TaskReference TaskReferenceFrom(const TaskParams& task) {
  TaskReference r;
  r.force_N = task.force_N;
  r.ramp = task.force_profile == "ramp";
  r.ramp_s = task.force_ramp_s;
  r.start_x_m = task.path_start_x_m;
  r.tracking_start_s = task.tracking_start_s;
  r.speed_m_per_s = task.path_speed_m_per_s;
  return r;
}

}  // namespace fb
