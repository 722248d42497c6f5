#include "plant/slider/slider_plant.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_guard.h"

namespace fb {

SliderPlant::SliderPlant(const Scenario& s)
    : MujocoPlant(ReadModelFile(s.plant.As<SliderParams>().model), s.plant.As<SliderParams>().model,
                  s.period_s(), s.timestep_s(), IntegratorFromName(s.physics.integrator)) {
  const SliderParams& p = s.plant.As<SliderParams>();
  const SpringPlateParams& w = s.workpiece.As<SpringPlateParams>();
  const std::string& name = model_name();
  mjModel* mm = m();

  const int tool_j = RequireId(mm, mjOBJ_JOINT, "tool_z", name);
  plate_jnt_ = RequireId(mm, mjOBJ_JOINT, "plate_z", name);
  tool_qpos_ = mm->jnt_qposadr[tool_j];
  tool_dof_ = mm->jnt_dofadr[tool_j];
  plate_qpos_ = mm->jnt_qposadr[plate_jnt_];
  plate_dof_ = mm->jnt_dofadr[plate_jnt_];
  servo_act_ = RequireId(mm, mjOBJ_ACTUATOR, "tool_servo", name);
  const int tool_body = RequireId(mm, mjOBJ_BODY, "tool", name);
  const int plate_body = RequireId(mm, mjOBJ_BODY, "plate", name);

  // Plant parameters (eq. 48 friction; the slide's own mass m).
  SetSubtreeMass(mm, tool_body, p.tool_mass_kg);
  mm->dof_damping[tool_dof_] = p.viscous_friction_N_s_per_m;
  mm->dof_frictionloss[tool_dof_] = p.coulomb_friction_N;
  servo_.estimated_mass_kg = p.estimated_mass_kg;
  servo_.omega_rad_per_s = 2.0 * M_PI * p.servo_frequency_Hz;
  servo_.zeta = p.servo_damping_ratio;

  // Workpiece: the plate on its spring; the contact far stiffer than k_e.
  SetSubtreeMass(mm, plate_body, w.plate_mass_kg);
  mm->dof_damping[plate_dof_] = w.plate_damping_N_s_per_m;
  stiffness_ = w.Stiffness();
  profile_ = w.Profile(s.task.path_start_x_m);
  mm->jnt_stiffness[plate_jnt_] = stiffness_.At(0.0);
  const int pair = RequireId(mm, mjOBJ_PAIR, "roller_plate", name);
  mm->pair_solref[mjNREF * pair + 0] = w.contact_timeconst_s;
  mm->pair_solimp[mjNIMP * pair + 0] = w.contact_impedance;
  mm->pair_solimp[mjNIMP * pair + 1] = w.contact_impedance;
  SetConst(mm, d(), name);
  plate_weight_N_ = mm->body_subtreemass[plate_body] * (-mm->opt.gravity[2]);
  initial_gap_m_ = s.task.initial_gap_m;

  SetContactGeoms({RequireId(mm, mjOBJ_GEOM, "roller", name)},
                  {RequireId(mm, mjOBJ_GEOM, "plate", name)});
  SetForceSensor(RequireId(mm, mjOBJ_SENSOR, "ft_force", name),
                 RequireId(mm, mjOBJ_SITE, "ft_site", name),
                 RequireId(mm, mjOBJ_BODY, "sensor", name));
  FinishModel(
      "While a run goes on, the plant writes before every physics step: plate_z's stiffness "
      "k_e(t) (paper eq. 47; written here: k_e(0)) and its springref, the plate's rest height "
      "under the path (the profile; written here: 0), the fixture force that carries the "
      "plate's weight (applied force on plate_z) and the servo force (control of tool_servo). "
      "At reset it puts the tool at the initial gap (tool_z).");

  extra_names_ = {"servo_force_N", "plate_z_m", "surface_rest_z_m", "k_e_N_per_m"};
  extras_.assign(extra_names_.size(), 0.0);
}

void SliderPlant::Reset() {
  ResetData(m(), d(), model_name());
  d()->qpos[tool_qpos_] = initial_gap_m_;
  last_servo_force_N_ = 0.0;
  z_from_ = z_to_ = initial_gap_m_;
  tick_t0_ = 0.0;
  BeforeStep(0.0, 0.0, initial_gap_m_, profile_.start_x_m);
  std::string err;
  if (!ForwardAndRead(profile_.start_x_m, &err))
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
  // The workpiece: k_e(t) and the rest height of the plate under the path; the fixture carries
  // the plate's weight so that its rest height is exactly the profile.
  mm->jnt_stiffness[plate_jnt_] = stiffness_.At(t_s);
  mm->qpos_spring[plate_qpos_] = profile_.HeightAt(x_path_m);
  dd->qfrc_applied[plate_dof_] = plate_weight_N_;
  // The servo, at the physics rate, on the finely interpolated command.
  const double s = std::clamp((t_s - tick_t0_) / period_s(), 0.0, 1.0);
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
  extras_[1] = d()->qpos[plate_qpos_];
  extras_[2] = m()->qpos_spring[plate_qpos_];
  extras_[3] = m()->jnt_stiffness[plate_jnt_];
}

}  // namespace fb
