#include "plant/spring_plate/spring_plate.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/text.h"
#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_plant.h"

namespace fb {

double SpringStiffness::At(double t_s) const {
  return mean_N_per_m + amplitude_N_per_m * std::sin(frequency_rad_per_s * t_s);
}

double SurfaceProfile::SlopeAt(double x_m) const {
  const double s = x_m - start_x_m;
  switch (type) {
    case ProfileType::kPlane:
      return 0.0;
    case ProfileType::kSlope:
      return grade;
    case ProfileType::kSine: {
      const double k = 2.0 * M_PI / wavelength_m;
      return amplitude_m * k * std::cos(k * s);
    }
  }
  return 0.0;
}

double SurfaceProfile::HeightAt(double x_m) const {
  const double s = x_m - start_x_m;
  switch (type) {
    case ProfileType::kPlane:
      return 0.0;
    case ProfileType::kSlope:
      return grade * s;
    case ProfileType::kSine:
      return amplitude_m * std::sin(2.0 * M_PI * s / wavelength_m);
  }
  return 0.0;
}

const EnumChoice<ProfileType>& SpringPlateParams::ProfileChoice() {
  static const EnumChoice<ProfileType> kChoice =
      ChoiceOf<ProfileType>("profile",
                            {{"plane", ProfileType::kPlane},
                             {"slope", ProfileType::kSlope},
                             {"sine", ProfileType::kSine}},
                            "surface under the path: flat, rising linearly, or sinusoidal");
  return kChoice;
}

const std::string& SpringPlateParams::ProfileName() const {
  return EnumName(ProfileChoice(), profile);
}

std::string CheckSpringPlate(const SpringPlateParams& p, const SectionContext& cx) {
  if (p.stiffness_amplitude_N_per_m >= p.stiffness_N_per_m)
    return "stiffness_amplitude_N_per_m: " + NumberText(p.stiffness_amplitude_N_per_m) +
           " must be below stiffness_N_per_m (" + NumberText(p.stiffness_N_per_m) +
           ") so that k_e(t) stays positive";
  return CheckTimeConstant("contact_timeconst_s", p.contact_timeconst_s, cx.timestep_s);
}

namespace {

// Half thickness and half width of the plate [m]; the roller is 0.07 m long with its caps.
constexpr double kPlateHalfThickness_m = 0.01;
constexpr double kPlateHalfWidth_m = 0.04;
// Half length of the kRestHeight plate, under the tool at x = 0 [m].
constexpr double kRestPlateHalfLength_m = 0.12;

}  // namespace

SpringPlate::SpringPlate(const Scenario& s, PlateProfile how, double floor_z_m)
    : w_(s.workpiece.As<SpringPlateParams>()), how_(how) {
  const TaskParams& t = s.task;
  const bool shaped = how_ == PlateProfile::kShape;
  stiffness_ = w_.Stiffness();
  profile_ = w_.Profile(t.path_start_x_m);
  const double x0 = t.path_start_x_m;
  const double travel = t.PathTravel_m();
  const double x_lo =
      shaped ? std::min(x0, x0 + travel) - w_.plate_overhang_m : -kRestPlateHalfLength_m;
  const double x_hi =
      shaped ? std::max(x0, x0 + travel) + w_.plate_overhang_m : kRestPlateHalfLength_m;
  const int n = shaped && profile_.type == ProfileType::kSine
                    ? std::max(1, static_cast<int>(std::ceil((x_hi - x_lo) / w_.profile_segment_m)))
                    : 1;
  auto top = [&](double x) { return shaped ? profile_.HeightAt(x) : 0.0; };
  // The profile's unit normal (up) at x.
  auto slope = [&](double x) { return profile_.SlopeAt(x); };
  auto normal_x = [&](double x) { return -slope(x) / std::hypot(1.0, slope(x)); };
  auto normal_z = [&](double x) { return 1.0 / std::hypot(1.0, slope(x)); };

  std::ostringstream wb, c;
  double z_min = 0.0;
  wb << "    <!-- spring-mounted plate (paper §IV): profile " << w_.ProfileName()
     << (shaped ? " as its shape, " : " as its rest height, ") << n
     << " segment(s) from x = " << MjcfNumber(x_lo) << " to " << MjcfNumber(x_hi) << " m -->\n"
     << "    <body name=\"plate\" pos=\"0 0 0\">\n"
     << "      <joint name=\"plate_z\" type=\"slide\" axis=\"0 0 1\" stiffness=\""
     << MjcfNumber(stiffness_.At(0.0)) << "\" damping=\"" << MjcfNumber(w_.plate_damping_N_s_per_m)
     << "\"/>\n";
  const bool chords = n > 1;
  const std::string pair_end =
      std::string(shaped ? "condim=\"1\""
                         : "condim=\"3\" friction=\"0.3 0.3 0.005 0.0001 0.0001\"") +
      " solref=\"" + MjcfNumber(w_.contact_timeconst_s) + " 1\" solimp=\"" +
      MjcfNumber(w_.contact_impedance) + " " + MjcfNumber(w_.contact_impedance) + " 0.001\"/>\n";
  for (int i = 0; i < n; ++i) {
    const double xa = x_lo + (x_hi - x_lo) * i / n, xb = x_lo + (x_hi - x_lo) * (i + 1) / n;
    const std::string name = "plate_seg" + std::to_string(i);
    if (chords) {
      // Capsule i of radius ρ lies along the chord from Q(xa) to Q(xb), Q(x) the point ρ below
      // the profile along its normal: the capsules' union is the chord polygon of that inner
      // offset curve, grown by ρ, so the roller rides it as it would ride the profile (within
      // the chord error), and a capsule-capsule contact is a closed-form test.
      const double qa[2] = {xa - kPlateHalfThickness_m * normal_x(xa),
                            top(xa) - kPlateHalfThickness_m * normal_z(xa)};
      const double qb[2] = {xb - kPlateHalfThickness_m * normal_x(xb),
                            top(xb) - kPlateHalfThickness_m * normal_z(xb)};
      z_min = std::min(z_min, std::min(top(xa), top(xb)));
      wb << "      <geom name=\"" << name << "\" type=\"capsule\" fromto=\"" << MjcfNumber(qa[0])
         << " 0 " << MjcfNumber(qa[1]) << " " << MjcfNumber(qb[0]) << " 0 " << MjcfNumber(qb[1])
         << "\" size=\"" << MjcfNumber(kPlateHalfThickness_m)
         << "\" mass=\"0\" material=\"plate\"/>\n";
    } else {
      // One box whose top face is the chord from (xa, ha) to (xb, hb): plane and slope, exact.
      const double ha = top(xa), hb = top(xb);
      const double len = std::hypot(xb - xa, hb - ha);
      const double ux = (xb - xa) / len, uz = (hb - ha) / len;
      const double cx = 0.5 * (xa + xb) + kPlateHalfThickness_m * uz;
      const double cz = 0.5 * (ha + hb) - kPlateHalfThickness_m * ux;
      z_min = std::min(z_min, std::min(ha, hb));
      wb << "      <geom name=\"" << name << "\" type=\"box\" pos=\"" << MjcfNumber(cx) << " 0 "
         << MjcfNumber(cz) << "\" xyaxes=\"" << MjcfNumber(ux) << " 0 " << MjcfNumber(uz)
         << " 0 1 0\" size=\"" << MjcfNumber(0.5 * len) << " " << MjcfNumber(kPlateHalfWidth_m)
         << " " << MjcfNumber(kPlateHalfThickness_m) << "\" material=\"plate\"/>\n";
    }
    c << "    <pair name=\"roller_" << name << "\" geom1=\"roller\" geom2=\"" << name << "\" "
      << pair_end;
    fragment_.surface_geoms.push_back(name);
  }
  if (chords) {
    // The capsules are massless and the plate's mass sits in a slab below them (a box of
    // principal axes along the world's, which the MJCF written back reproduces bit for bit;
    // the plate only slides along z, so its inertia does not matter).
    const double z_top = z_min - 2.0 * kPlateHalfThickness_m;
    wb << "      <geom name=\"plate_base\" type=\"box\" pos=\"" << MjcfNumber(0.5 * (x_lo + x_hi))
       << " 0 " << MjcfNumber(z_top - kPlateHalfThickness_m) << "\" size=\""
       << MjcfNumber(0.5 * (x_hi - x_lo)) << " " << MjcfNumber(kPlateHalfWidth_m) << " "
       << MjcfNumber(kPlateHalfThickness_m) << "\" material=\"plate\"/>\n";
    z_min = z_top;
  }
  wb << "    </body>\n";
  const double x_mid = 0.5 * (x_lo + x_hi);
  wb << "    <geom name=\"plate_mount\" type=\"cylinder\" fromto=\"" << MjcfNumber(x_mid) << " 0 "
     << MjcfNumber(floor_z_m) << " " << MjcfNumber(x_mid) << " 0 "
     << MjcfNumber(z_min - 2.5 * kPlateHalfThickness_m)
     << "\" size=\"0.008\" material=\"steel\"/>\n";
  fragment_.worldbody = wb.str();
  fragment_.contact = c.str();
  fragment_.asset = "    <material name=\"plate\" rgba=\"0.85 0.55 0.25 1\"/>\n";
  extra_names_ = {"plate_z_m", shaped ? "surface_z_m" : "surface_rest_z_m", "k_e_N_per_m"};
}

void SpringPlate::Bind(mjModel* m, const std::string& model_name) {
  plate_body_ = RequireId(m, mjOBJ_BODY, "plate", model_name);
  plate_jnt_ = RequireId(m, mjOBJ_JOINT, "plate_z", model_name);
  plate_qpos_ = m->jnt_qposadr[plate_jnt_];
  plate_dof_ = m->jnt_dofadr[plate_jnt_];
  // The plate is one body: its mass is set exactly, its inertia scaled with it.
  const double scale = w_.plate_mass_kg / m->body_mass[plate_body_];
  m->body_mass[plate_body_] = w_.plate_mass_kg;
  for (int i = 0; i < 3; ++i) m->body_inertia[3 * plate_body_ + i] *= scale;
}

void SpringPlate::BeforeStep(mjModel* m, mjData* d, double t_s, double x_path_m) const {
  m->jnt_stiffness[plate_jnt_] = stiffness_.At(t_s);
  if (how_ == PlateProfile::kRestHeight) m->qpos_spring[plate_qpos_] = profile_.HeightAt(x_path_m);
  d->qfrc_applied[plate_dof_] = m->body_subtreemass[plate_body_] * (-m->opt.gravity[2]);
}

std::string SpringPlate::RuntimeNote() const {
  if (how_ == PlateProfile::kRestHeight)
    return "the spring plate: plate_z's stiffness k_e(t) (paper eq. 47; written here: k_e(0)) "
           "and its springref, the plate's rest height under the path (the profile; written "
           "here: 0), and the fixture force that carries the plate's weight (applied force on "
           "plate_z).";
  return "the spring plate: plate_z's stiffness k_e(t) (paper eq. 47; written here: k_e(0)) "
         "and the fixture force that carries the plate's weight (applied force on plate_z).";
}

void SpringPlate::SurfaceBand(double x_m, double force_N, double* lo_m, double* hi_m) const {
  const double k_min = stiffness_.mean_N_per_m - stiffness_.amplitude_N_per_m;
  *hi_m = profile_.HeightAt(x_m);
  *lo_m = *hi_m - force_N / k_min;
}

void SpringPlate::Extras(const mjModel* m, const mjData* d, double x_m, double* out) const {
  out[0] = d->qpos[plate_qpos_];
  out[1] = how_ == PlateProfile::kShape ? profile_.HeightAt(x_m) + d->qpos[plate_qpos_]
                                        : m->qpos_spring[plate_qpos_];
  out[2] = m->jnt_stiffness[plate_jnt_];
}

}  // namespace fb
