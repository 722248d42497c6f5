#include "plant/mujoco_plant.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"
#include "core/ticks.h"
#include "plant/mujoco_guard.h"

namespace fb {
namespace {

bool Contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// |qvel| beyond this means the state has left any physical meaning for a benchmark plant.
constexpr double kMaxSpeed = 100.0;  // [m/s or rad/s]

}  // namespace

int RequireId(const mjModel* m, mjtObj type, const char* name, const std::string& model_name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0)
    throw InputError(model_name + ": the model has no " + mju_type2Str(type) + " named \"" + name +
                     "\"");
  return id;
}

void SetSubtreeMass(mjModel* m, int body, double mass_kg) {
  auto in_subtree = [&](int b) {
    for (int p = b; p > 0; p = m->body_parentid[p])
      if (p == body) return true;
    return false;
  };
  double total = 0.0;
  for (int b = 0; b < m->nbody; ++b)
    if (in_subtree(b)) total += m->body_mass[b];
  const double scale = mass_kg / total;
  for (int b = 0; b < m->nbody; ++b)
    if (in_subtree(b)) {
      m->body_mass[b] *= scale;
      for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] *= scale;
    }
}

MujocoPlant::MujocoPlant(mjModel* m, std::string model_name, double period_s, double timestep_s,
                         int integrator)
    : m_(m), model_name_(std::move(model_name)), period_s_(period_s) {
  m->opt.timestep = timestep_s;
  m->opt.integrator = integrator;
  n_sub_ = static_cast<int>(ExactRatio(period_s, m->opt.timestep));
  if (n_sub_ <= 0)
    throw InputError(model_name_ + ": the control period is not a whole number of timesteps");
  d_.reset(MakeData(m, model_name_));
}

void MujocoPlant::SetContactGeoms(std::vector<int> tool_geoms, std::vector<int> workpiece_geoms) {
  tool_geoms_ = std::move(tool_geoms);
  workpiece_geoms_ = std::move(workpiece_geoms);
}

void MujocoPlant::SetForceSensor(int sensor_id, int site_id, int sensed_body_id) {
  sensor_adr_ = m_->sensor_adr[sensor_id];
  site_id_ = site_id;
  sensed_body_ = sensed_body_id;
}

void MujocoPlant::CaptureModelXml() {
  // mj_saveLastXML writes the model's real-valued parameters back into the last parsed XML.
  char tmpl[] = "/tmp/forcebench-model-XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) throw InputError("cannot create a temporary file for the model");
  close(fd);
  char err[1000] = "";
  const int ok = mj_saveLastXML(tmpl, m_.get(), err, sizeof(err));
  std::ifstream in(tmpl);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::remove(tmpl);
  if (!ok) throw InputError(model_name_ + ": cannot write the model back as MJCF: " + err);
  model_xml_ = ss.str();
}

bool MujocoPlant::ForwardAndRead(double x_path_m, std::string* reason) {
  if (!GuardedForward(m_.get(), d_.get(), reason)) return false;
  double f = 0.0;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const bool ours = (Contains(tool_geoms_, c.geom1) && Contains(workpiece_geoms_, c.geom2)) ||
                      (Contains(tool_geoms_, c.geom2) && Contains(workpiece_geoms_, c.geom1));
    if (!ours) continue;
    mjtNum wrench[6];
    mj_contactForce(m_.get(), d_.get(), i, wrench);
    f += wrench[0];  // normal component, contact frame
  }
  reading_.f_true_N = f;
  if (sensor_adr_ >= 0) {
    // The force sensor gives the force on the sensed subtree from its parent, in the site
    // frame. Rotated to world, its z component is the subtree's weight minus the contact force
    // (at rest); subtracting it from the static weight (the tare of a sensor zeroed in free air)
    // leaves the pressing force, plus whatever inertial force accelerating the subtree takes.
    const mjtNum* fs = d_->sensordata + sensor_adr_;
    const mjtNum* R = d_->site_xmat + 9 * site_id_;
    const double fz_world = R[6] * fs[0] + R[7] * fs[1] + R[8] * fs[2];
    const double weight = m_->body_subtreemass[sensed_body_] * (-m_->opt.gravity[2]);
    reading_.f_sensor_N = weight - fz_world;
  }
  AfterForward(x_path_m);
  return true;
}

AdvanceResult MujocoPlant::Advance(Tick k, double x_c_m, double z_c_m, const PathState& path) {
  AdvanceResult r;
  const double dt = m_->opt.timestep;
  const int warnings_before = DivergenceWarningCount(d_.get());
  BeginTick(k, x_c_m, z_c_m);
  for (int i = 0; i < n_sub_; ++i) {
    const double t = TickTime(k, period_s_) + i * dt;
    BeforeStep(t, x_c_m, z_c_m, path.x_m + path.speed_m_per_s * (i * dt));
    std::string err;
    if (!GuardedStep(m_.get(), d_.get(), &err)) {
      r.ok = false;
      r.reason = "MuJoCo error: " + err;
      return r;
    }
    if (DivergenceWarningCount(d_.get()) != warnings_before) {
      r.ok = false;
      r.reason = "MuJoCo reported " + FirstDivergenceWarning(d_.get()) +
                 " (a bad number in the state; MuJoCo reset the simulation)";
      return r;
    }
    for (int j = 0; j < m_->nv; ++j) {
      if (!(std::fabs(d_->qvel[j]) < kMaxSpeed)) {
        r.ok = false;
        const char* joint = mj_id2name(m_.get(), mjOBJ_JOINT, m_->dof_jntid[j]);
        char buf[200];
        std::snprintf(buf, sizeof(buf),
                      "joint %s moves at %.4g (m/s or rad/s), beyond the "
                      "sanity bound %g",
                      joint ? joint : "?", d_->qvel[j], kMaxSpeed);
        r.reason = buf;
        return r;
      }
    }
  }
  // Invariant: n_sub steps advance the physics by exactly one control period.
  if (std::fabs(d_->time - TickTime(k + 1, period_s_)) > 1e-9 * (1.0 + d_->time))
    throw std::logic_error("physics time " + std::to_string(d_->time) + " != t_{k+1}");
  if (!ForwardAndRead(path.x_m + path.speed_m_per_s * period_s_, &r.reason)) {
    r.ok = false;
    r.reason = "MuJoCo error: " + r.reason;
  }
  return r;
}

}  // namespace fb
