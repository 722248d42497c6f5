#include "plant/tape/tape_rest_pose.h"

#include <cmath>
#include <deque>
#include <mutex>
#include <utility>

#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_guard.h"

namespace fb {
namespace {

void Kinematics(const mjModel* m, mjData* d) {
  CallMujoco("tape-probe.xml: mj_kinematics", [m, d] { mj_kinematics(m, d); });
}

StandaloneOptions StandaloneFor(const TapeSettleOptions& o, bool gravity = true) {
  StandaloneOptions so;
  so.timestep_s = o.timestep_s;
  so.integrator = o.integrator;
  so.gravity = gravity;
  return so;
}

// Rest poses already settled in this process, by what they depend on (ComputeTapeRestPose): a
// sweep's tasks on one tape, or a benchmark's rounds, settle it once.
constexpr std::size_t kRestPoseCacheSize = 16;
std::mutex& RestPoseCacheMutex() {
  static std::mutex m;
  return m;
}
std::deque<std::pair<std::string, TapeRestPose>>& RestPoseCache() {
  static std::deque<std::pair<std::string, TapeRestPose>> cache;
  return cache;
}

// The standalone model of p, compiled from its text.
TapeSim TapeSimOf(const TapeParams& p, const std::string& mjcf) {
  TapeSim s;
  s.m.reset(LoadModelFromString(mjcf, "tape-probe.xml"));
  s.d.reset(MakeData(s.m.get(), "tape-probe.xml"));
  s.tape = std::make_unique<TapeBinding>(s.m.get(), p, "tape-probe.xml");
  TakeMujocoWarnings();
  return s;
}

}  // namespace

bool TapeSim::Step() {
  std::string err;
  if (!GuardedStep(m.get(), d.get(), &err)) {
    warnings.push_back("MuJoCo error: " + err);
    return false;
  }
  return Healthy();
}

bool TapeSim::Healthy() {
  for (std::string& w : TakeMujocoWarnings()) warnings.push_back(std::move(w));
  // Every MuJoCo warning counter, not only the divergence ones.
  for (int w = 0; w < mjNWARNING; ++w)
    if (d->warning[w].number > 0)
      warnings.push_back("MuJoCo warning counter " + std::to_string(w) + " is " +
                         std::to_string(d->warning[w].number));
  return warnings.empty();
}

void TapeSim::SetDampingCoefficient(double beta) {
  for (int j : tape->hinge_joints()) m->dof_damping[m->jnt_dofadr[j]] = beta * m->jnt_stiffness[j];
  const int cap = mj_name2id(m.get(), mjOBJ_JOINT, "tape_endcap_hinge");
  if (cap >= 0) m->dof_damping[m->jnt_dofadr[cap]] = beta * m->jnt_stiffness[cap];
}

TapeSim MakeTapeSim(const TapeParams& p, bool gravity, const TapeSettleOptions& o,
                    const std::string& extra_worldbody,
                    const std::vector<std::string>& tool_geoms) {
  StandaloneOptions so = StandaloneFor(o, gravity);
  so.extra_worldbody = extra_worldbody;
  return TapeSimOf(p, StandaloneTapeMjcf(BuildTapeFragment(p, tool_geoms), so));
}

SettleResult SettleTape(TapeSim& s, double a_m, double force_N, const TapeSettleOptions& o) {
  SettleResult r;
  const TapeParams& p = s.tape->params();
  const double x = p.clamp_x_m + a_m;
  double offset = 0.0;
  const int body = s.tape->SegmentBody(x, &offset);
  std::string err;
  if (!GuardedForward(s.m.get(), s.d.get(), &err)) s.warnings.push_back("MuJoCo error: " + err);
  mjtNum rest[3];
  s.tape->MaterialPoint(s.d.get(), x, rest);
  const int chunk = static_cast<int>(std::lround(0.1 / o.timestep_s));
  const mjtNum f[3] = {0.0, 0.0, -force_N}, t[3] = {0.0, 0.0, 0.0};
  const int max_chunks = static_cast<int>(std::ceil(o.max_settle_s / 0.1));
  double last = 0.0, deflection = 0.0;
  for (int c = 0; c < max_chunks && s.warnings.empty(); ++c) {
    for (int i = 0; i < chunk; ++i) {
      mju_zero(s.d->qfrc_applied, s.m->nv);
      mjtNum point[3];
      s.tape->MaterialPoint(s.d.get(), x, point);
      mj_applyFT(s.m.get(), s.d.get(), f, t, point, body, s.d->qfrc_applied);
      if (!s.Step()) break;
    }
    Kinematics(s.m.get(), s.d.get());
    mjtNum now[3];
    s.tape->MaterialPoint(s.d.get(), x, now);
    deflection = rest[2] - now[2];
    r.settle_s = (c + 1) * 0.1;
    if (c > 0 && std::fabs(deflection - last) <= o.settle_tolerance * std::fabs(deflection)) {
      r.settled = true;
      break;
    }
    last = deflection;
  }
  r.deflection_m = deflection;
  return r;
}

namespace {

// The settle itself: the tape alone under gravity (mjcf: its standalone model), damped by
// beta × stiffness.
TapeRestPose SettleRestPose(const TapeParams& p, const std::string& mjcf,
                            const TapeSettleOptions& o, double beta) {
  TapeRestPose pose;
  TapeSim s = TapeSimOf(p, mjcf);
  s.SetDampingCoefficient(beta);
  const double a = p.support == TapeSupport::kClamped ? 0.5 * p.length_m : p.length_m;
  const SettleResult r = SettleTape(s, a, 0.0, o);
  pose.sag_m = r.deflection_m;
  pose.settled = r.settled;
  for (int j = 0; j < s.m->njnt; ++j) {
    pose.joints.push_back(mj_id2name(s.m.get(), mjOBJ_JOINT, j));
    pose.qpos.push_back(s.d->qpos[s.m->jnt_qposadr[j]]);
  }
  pose.warnings = s.warnings;
  return pose;
}

}  // namespace

TapeRestPose ComputeTapeRestPose(const TapeParams& p, const TapeSettleOptions& o) {
  TapeParams settle = p;
  settle.damping_ratio = o.settle_damping_ratio;
  const double beta = settle.StiffnessDampingCoefficient_s();
  // What the settle depends on, all of it: the standalone model's text, the damping it settles
  // with and the options.
  const std::string mjcf = StandaloneTapeMjcf(BuildTapeFragment(p, {}), StandaloneFor(o));
  const std::string key = mjcf + "\n" + MjcfNumber(beta) + " " + MjcfNumber(o.max_settle_s) + " " +
                          MjcfNumber(o.settle_tolerance);
  {
    std::lock_guard<std::mutex> lock(RestPoseCacheMutex());
    for (const auto& [k, pose] : RestPoseCache())
      if (k == key) return pose;
  }
  TapeRestPose pose = SettleRestPose(p, mjcf, o, beta);
  std::lock_guard<std::mutex> lock(RestPoseCacheMutex());
  auto& cache = RestPoseCache();
  if (cache.size() >= kRestPoseCacheSize) cache.pop_front();
  cache.emplace_back(key, pose);
  return pose;
}

void ApplyTapeRestPose(const mjModel* m, mjData* d, const TapeRestPose& pose,
                       const std::string& model_name) {
  for (size_t i = 0; i < pose.joints.size(); ++i) {
    const int j = RequireId(m, mjOBJ_JOINT, pose.joints[i].c_str(), model_name);
    d->qpos[m->jnt_qposadr[j]] = pose.qpos[i];
    d->qvel[m->jnt_dofadr[j]] = 0.0;
  }
}

}  // namespace fb
