#include "validation/tape_probe.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "plant/mujoco/mujoco_guard.h"
#include "plant/tape/tape_model.h"

namespace fb {
namespace {

using Clock = std::chrono::steady_clock;

// A roller (capsule along y on a vertical slide) whose lowest point touches the tape's top
// surface above rest coordinate x.
struct Roller {
  bool present = false;
  double x_m = 0.0;
  double radius_m = 0.02;
};

void Kinematics(const mjModel* m, mjData* d) {
  CallMujoco("tape-probe.xml: mj_kinematics", [m, d] { mj_kinematics(m, d); });
}

constexpr double kRollerMass_kg = 0.1;
constexpr double kRollerDamping_N_s_per_m = 10.0;  // about critical on the tape's 512 N/m

TapeSim MakeSimAsIs(const TapeParams& p, bool gravity, const ProbeOptions& o,
                    const Roller& roller) {
  std::string extra;
  std::vector<std::string> tools;
  if (roller.present) {
    char body[512];
    std::snprintf(
        body, sizeof(body),
        "    <body name=\"probe\" pos=\"%.17g 0 %.17g\">\n"
        "      <joint name=\"probe_z\" type=\"slide\" axis=\"0 0 1\" damping=\"%g\"/>\n"
        "      <geom name=\"probe_roller\" type=\"capsule\" fromto=\"0 -0.015 0 0 0.015 0\" "
        "size=\"%.17g\" mass=\"%g\" contype=\"0\" conaffinity=\"0\"/>\n"
        "    </body>\n",
        roller.x_m, p.top_z_m + roller.radius_m, kRollerDamping_N_s_per_m, roller.radius_m,
        kRollerMass_kg);
    extra = body;
    tools.push_back("probe_roller");
  }
  return MakeTapeSim(p, gravity, o, extra, tools);
}

TapeSim MakeSim(TapeParams p, ProbeSupport support, bool gravity, const ProbeOptions& o) {
  switch (support) {
    case ProbeSupport::kCantilever:
      p.support = TapeSupport::kElastic;
      p.support_stiffness_N_per_m = 0.0;
      p.support_damping_N_s_per_m = 0.0;
      break;
    case ProbeSupport::kClampedClamped:
    case ProbeSupport::kSimplySupported:
      p.support = TapeSupport::kClamped;
      break;
    case ProbeSupport::kClampedSpring:
      if (p.support == TapeSupport::kClamped) p.support = TapeSupport::kElastic;
      break;
  }
  TapeSim s = MakeSimAsIs(p, gravity, o, Roller{});
  if (support == ProbeSupport::kSimplySupported) {
    // Pins at both ends: the clamp hinges lose their stiffness (the far one keeps its slide).
    s.m->jnt_stiffness[s.tape->hinge_joints().front()] = 0.0;
    s.m->jnt_stiffness[mj_name2id(s.m.get(), mjOBJ_JOINT, "tape_endcap_hinge")] = 0.0;
  }
  return s;
}

}  // namespace

StaticProbeResult ProbeStaticStiffness(const TapeParams& p, ProbeSupport support, double a_m,
                                       double force_N, const ProbeOptions& o) {
  StaticProbeResult r;
  TapeSim s = MakeSim(p, support, /*gravity=*/false, o);
  TapeParams settle = p;
  settle.damping_ratio = o.settle_damping_ratio;
  s.SetDampingCoefficient(settle.StiffnessDampingCoefficient_s());
  const auto t0 = Clock::now();
  const SettleResult sr = SettleTape(s, a_m, force_N, o);
  r.deflection_m = sr.deflection_m;
  r.settle_s = sr.settle_s;
  r.settled = sr.settled;
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.stiffness_N_per_m = force_N / r.deflection_m;
  r.warnings = s.warnings;
  return r;
}
FrequencyProbeResult ProbeCantileverFrequency(const TapeParams& p, double record_s,
                                              const ProbeOptions& o) {
  FrequencyProbeResult r;
  TapeSim s = MakeSim(p, ProbeSupport::kCantilever, /*gravity=*/false, o);
  TapeParams settle = p;
  settle.damping_ratio = o.settle_damping_ratio;
  s.SetDampingCoefficient(settle.StiffnessDampingCoefficient_s());
  // Static shape under a tip load of about 1 % of L deflection, then release.
  const double EI = p.BendingStiffness_N_m2();
  const double force = 0.01 * p.length_m * 3.0 * EI / std::pow(p.length_m, 3);
  SettleTape(s, p.length_m, force, o);
  s.SetDampingCoefficient(p.StiffnessDampingCoefficient_s());
  mju_zero(s.d->qfrc_applied, s.m->nv);
  mju_zero(s.d->qvel, s.m->nv);
  const int tip = mj_name2id(s.m.get(), mjOBJ_SITE, "tape_tip");
  const double z_rest = p.top_z_m - 0.5 * p.thickness_m;
  const int steps = static_cast<int>(std::lround(record_s / o.timestep_s));
  double prev = 0.0, first = -1.0, last = -1.0;
  for (int k = 0; k <= steps && s.warnings.empty(); ++k) {
    Kinematics(s.m.get(), s.d.get());
    const double z = s.d->site_xpos[3 * tip + 2] - z_rest;
    const double t = k * o.timestep_s;
    if (k > 0 && prev < 0.0 && z >= 0.0) {
      const double tc = t - o.timestep_s * z / (z - prev);
      if (first < 0.0) first = tc;
      last = tc;
      ++r.crossings;
    }
    prev = z;
    if (k < steps) s.Step();
  }
  if (r.crossings >= 2) r.frequency_Hz = (r.crossings - 1) / (last - first);
  r.warnings = s.warnings;
  return r;
}

RollerProbeResult ProbeRollerContact(const TapeParams& p, double a_m, double force_N,
                                     double radius_m, const ProbeOptions& o) {
  RollerProbeResult r;
  const double x = p.clamp_x_m + a_m;
  // The tape keeps its own damping here: MuJoCo's constraint solver does not see the Euler
  // integrator's implicit joint damping, and heavy hinge damping under a stiff contact chatters.
  TapeSim s = MakeSimAsIs(p, /*gravity=*/false, o, Roller{true, x, radius_m});
  const int probe = mj_name2id(s.m.get(), mjOBJ_JOINT, "probe_z");
  const int qadr = s.m->jnt_qposadr[probe], vadr = s.m->jnt_dofadr[probe];
  const int roller = mj_name2id(s.m.get(), mjOBJ_GEOM, "probe_roller");
  std::string err;
  if (!GuardedForward(s.m.get(), s.d.get(), &err)) s.warnings.push_back("MuJoCo error: " + err);
  mjtNum rest[3];
  s.tape->MaterialPoint(s.d.get(), x, rest);
  const int chunk = static_cast<int>(std::lround(0.1 / o.timestep_s));
  const int max_chunks = static_cast<int>(std::ceil(o.max_settle_s / 0.1));
  double last = 0.0;
  const auto t0 = Clock::now();
  for (int c = 0; c < max_chunks && s.warnings.empty(); ++c) {
    for (int i = 0; i < chunk; ++i) {
      s.d->qfrc_applied[vadr] = -force_N;
      if (!s.Step()) break;
    }
    const double z = s.d->qpos[qadr];
    r.settle_s = (c + 1) * 0.1;
    if (c > 0 && std::fabs(z - last) <= o.settle_tolerance * std::fabs(z)) {
      r.settled = true;
      break;
    }
    last = z;
  }
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!GuardedForward(s.m.get(), s.d.get(), &err)) s.warnings.push_back("MuJoCo error: " + err);
  r.roller_displacement_m = -s.d->qpos[qadr];
  r.stiffness_N_per_m = force_N / r.roller_displacement_m;
  mjtNum now[3];
  s.tape->MaterialPoint(s.d.get(), x, now);
  r.tape_deflection_m = rest[2] - now[2];
  for (int i = 0; i < s.d->ncon; ++i) {
    const mjContact& c = s.d->contact[i];
    if (c.geom1 != roller && c.geom2 != roller) continue;
    mjtNum wrench[6];
    mj_contactForce(s.m.get(), s.d.get(), i, wrench);
    r.contact_force_N += wrench[0];
    r.penetration_m = std::max(r.penetration_m, -c.dist);
    ++r.contacts;
  }
  r.warnings = s.warnings;
  return r;
}

double ProbeCostPerSimSecond(const TapeParams& p, double sim_s, const ProbeOptions& o) {
  // The roller pressing 3 N at midspan, the tape as configured, gravity on.
  const double x = p.clamp_x_m + 0.5 * p.length_m;
  TapeSim s = MakeSimAsIs(p, /*gravity=*/true, o, Roller{true, x, 0.02});
  const int probe = s.m->jnt_dofadr[mj_name2id(s.m.get(), mjOBJ_JOINT, "probe_z")];
  const int steps = static_cast<int>(std::lround(sim_s / o.timestep_s));
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) {
    s.tape->BeforeStep(s.d.get(), k * o.timestep_s);
    s.d->qfrc_applied[probe] = -3.0;
    if (!s.Step()) return -1.0;
  }
  return std::chrono::duration<double>(Clock::now() - t0).count() / sim_s;
}

}  // namespace fb
