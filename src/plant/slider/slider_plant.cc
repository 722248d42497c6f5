#include "plant/slider/slider_plant.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_guard.h"

namespace fb {

SliderPlant::SliderPlant(const Scenario& s, std::unique_ptr<Workpiece> workpiece)
    : MujocoPlant(ModelWithWorkpiece(s.plant.As<SliderParams>().model, *workpiece),
                  s.plant.As<SliderParams>().model, s.period_s(), s.timestep_s(),
                  IntegratorFromName(s.physics.integrator), s.control.command_delay_s),
      workpiece_(std::move(workpiece)) {
  const SliderParams& p = s.plant.As<SliderParams>();
  const std::string& name = model_name();
  mjModel* mm = m();

  const int tool_j = RequireId(mm, mjOBJ_JOINT, "tool_z", name);
  tool_qpos_ = mm->jnt_qposadr[tool_j];
  tool_dof_ = mm->jnt_dofadr[tool_j];
  servo_act_ = RequireId(mm, mjOBJ_ACTUATOR, "tool_servo", name);
  const int tool_body = RequireId(mm, mjOBJ_BODY, "tool", name);

  // Plant parameters (eq. 48 friction; the slide's own mass m), then the workpiece's own, then
  // the model constants.
  SetSubtreeMass(mm, tool_body, p.tool_mass_kg);
  mm->dof_damping[tool_dof_] = p.viscous_friction_N_s_per_m;
  mm->dof_frictionloss[tool_dof_] = p.coulomb_friction_N;
  servo_.estimated_mass_kg = p.estimated_mass_kg;
  servo_.omega_rad_per_s = 2.0 * M_PI * p.servo_frequency_Hz;
  servo_.zeta = p.servo_damping_ratio;
  workpiece_->Bind(mm, name);
  SetConst(mm, d(), name);

  // The tool starts the initial gap above the surface at the start of the path.
  start_x_m_ = s.task.path_start_x_m;
  double lo = 0.0, surface = 0.0;
  workpiece_->SurfaceBand(start_x_m_, s.task.force_N, &lo, &surface);
  initial_z_m_ = surface + s.task.initial_gap_m;

  SetContactGeoms({RequireId(mm, mjOBJ_GEOM, "roller", name)},
                  SurfaceGeomIds(mm, workpiece_->Fragment(), name));
  SetForceSensor(RequireId(mm, mjOBJ_SENSOR, "ft_force", name),
                 RequireId(mm, mjOBJ_SITE, "ft_site", name),
                 RequireId(mm, mjOBJ_BODY, "sensor", name));
  FinishModel(
      "While a run goes on, the plant writes before every physics step the servo force "
      "(control of tool_servo); " +
      workpiece_->RuntimeNote() + " At reset it puts the tool at the initial gap (tool_z).");

  extra_names_ = {"servo_force_N"};
  const std::vector<std::string>& wx = workpiece_->ExtraNames();
  extra_names_.insert(extra_names_.end(), wx.begin(), wx.end());
  extras_.assign(extra_names_.size(), 0.0);
}

void SliderPlant::Reset() {
  ResetData(m(), d(), model_name());
  workpiece_->ResetState(m(), d());
  d()->qpos[tool_qpos_] = initial_z_m_;
  last_servo_force_N_ = 0.0;
  z_from_ = z_to_ = initial_z_m_;
  tick_t0_ = 0.0;
  BeforeStep(0.0, 0.0, initial_z_m_, start_x_m_);
  std::string err;
  if (!ForwardAndRead(start_x_m_, &err))
    throw InputError(model_name() + ": MuJoCo error in the initial state: " + err);
}

void SliderPlant::BeginTick(Tick k, double /*x_c_m*/, double z_c_m) {
  z_from_ = z_to_;
  z_to_ = z_c_m;
  tick_t0_ = TickTime(k, period_s());
}

void SliderPlant::BeforeStep(double t_s, double /*x_c_m*/, double /*z_c_m*/, double x_path_m) {
  mjModel* mm = m();
  mjData* dd = d();
  // The workpiece (the spring plate: k_e(t), the rest height under the path, the fixture).
  workpiece_->BeforeStep(mm, dd, t_s, x_path_m);
  // The servo, at the physics rate, on the finely interpolated command.
  // Beyond 1 while a command delay holds the next command back: the servo goes on along this
  // tick's segment.
  const double s = std::max(0.0, (t_s - tick_t0_) / period_s());
  const double z_t = z_from_ + s * (z_to_ - z_from_);
  const double z_t_dot = (z_to_ - z_from_) / period_s();
  last_servo_force_N_ =
      servo_.Force(z_t, z_t_dot, dd->qpos[tool_qpos_], dd->qvel[tool_dof_], -mm->opt.gravity[2]);
  dd->ctrl[servo_act_] = last_servo_force_N_;
}

void SliderPlant::AfterForward(double x_path_m) {
  reading_.x_m = x_path_m;
  reading_.z_m = d()->qpos[tool_qpos_];
  extras_[0] = last_servo_force_N_;
  workpiece_->Extras(m(), d(), x_path_m, extras_.data() + 1);
}

}  // namespace fb
