#include "plant/tape/tape_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_plant.h"

namespace fb {
namespace {

std::string V3(double a, double b, double c) {
  return MjcfNumber(a) + " " + MjcfNumber(b) + " " + MjcfNumber(c);
}

std::string Indent(int depth) { return std::string(2 * depth + 4, ' '); }

// The far clamp's height anchor lies this far below the tape end: the tendon's length then
// changes by Δx² / (2 × 1 m) when the end slides by Δx, 5e-9 m for the 0.1 mm of a deflected
// tape, so the clamp holds the height and leaves the end axially free.
constexpr double kClampAnchorDepth_m = 1.0;
// The impedance of the far-clamp equalities (solimp d): as stiff as MuJoCo allows in practice.
constexpr double kClampImpedance = 0.9999;

}  // namespace

MjcfFragment BuildTapeFragment(const TapeParams& p, const std::vector<std::string>& tool_geoms) {
  const int n = p.segments;
  if (n < 1 || n > kMaxTapeSegments)
    throw std::invalid_argument("tape segments must be in [1, " + std::to_string(kMaxTapeSegments) +
                                "], got " + std::to_string(n));
  const double len = p.SegmentLength_m();
  const double beta = p.StiffnessDampingCoefficient_s();
  const double seg_mass = p.MassPerLength_kg_per_m() * len;
  const double z_axis = p.top_z_m - 0.5 * p.thickness_m;  // neutral axis at rest
  const double x_far = p.clamp_x_m + p.length_m;
  const bool clamped = p.support == TapeSupport::kClamped;

  MjcfFragment f;
  f.asset =
      "    <material name=\"tape_steel\" rgba=\"0.72 0.74 0.78 1\"/>\n"
      "    <material name=\"tape_clamp\" rgba=\"0.3 0.3 0.32 1\"/>\n"
      "    <material name=\"tape_spring\" rgba=\"0.85 0.75 0.2 1\"/>\n";
  f.defaults =
      "    <default class=\"tape\">\n"
      "      <joint type=\"hinge\" axis=\"0 1 0\" limited=\"false\" springref=\"0\" "
      "frictionloss=\"0\" armature=\"" +
      MjcfNumber(p.hinge_armature_kg_m2) +
      "\"/>\n"
      "      <geom contype=\"0\" conaffinity=\"0\" group=\"1\" material=\"tape_steel\"/>\n"
      "      <site group=\"3\" size=\"0.002\"/>\n"
      "    </default>\n";

  std::ostringstream w;
  w << "    <!-- steel tape: " << n << " segments of " << MjcfNumber(len)
    << " m, EI = " << MjcfNumber(p.BendingStiffness_N_m2()) << " N*m^2 -->\n";
  // A clamp's jaw: a static box 30 mm long around the tape, centred at x_centre.
  const auto jaw = [&](const char* name, double x_centre) {
    w << "    <geom name=\"" << name
      << "\" class=\"tape\" type=\"box\" material=\"tape_clamp\" pos=\""
      << V3(x_centre, 0.0, z_axis) << "\" size=\""
      << V3(0.015, 0.6 * p.width_m + 0.005, 0.5 * p.thickness_m + 0.006) << "\"/>\n";
  };
  jaw("tape_clamp_near", p.clamp_x_m - 0.015);
  for (int i = 0; i < n; ++i) {
    const int depth = i;
    const std::string id = std::to_string(i);
    const double k = p.HingeStiffness_N_m_per_rad(i);
    w << Indent(depth) << "<body name=\"tape_seg" << id << "\" pos=\""
      << (i == 0 ? V3(p.clamp_x_m, 0.0, z_axis) : V3(len, 0.0, 0.0)) << "\""
      << (i == 0 ? " childclass=\"tape\"" : "") << ">\n";
    w << Indent(depth + 1) << "<joint name=\"tape_hinge" << id << "\" stiffness=\"" << MjcfNumber(k)
      << "\" damping=\"" << MjcfNumber(beta * k) << "\"/>\n";
    w << Indent(depth + 1) << "<geom name=\"tape_seg" << id << "\" type=\"box\" pos=\""
      << V3(0.5 * len, 0.0, 0.0) << "\" size=\""
      << V3(0.5 * len, 0.5 * p.width_m, 0.5 * p.thickness_m) << "\" mass=\"" << MjcfNumber(seg_mass)
      << "\"/>\n";
    f.surface_geoms.push_back("tape_seg" + id);
    f.hinge_joints.push_back("tape_hinge" + id);
  }
  // The far end, inside the last segment.
  const int depth = n;
  w << Indent(depth) << "<site name=\"tape_tip\" pos=\"" << V3(len, 0.0, 0.0) << "\"/>\n";
  if (clamped) {
    // The part of the tape inside the far jaw: a light body on the far clamp's hinge, held by
    // the two equalities below. Its mass only keeps MuJoCo's inertia checks and the
    // constraints' scaling sound; it moves by micrometres.
    const double k_clamp = p.HingeStiffness_N_m_per_rad(n);
    w << Indent(depth) << "<body name=\"tape_endcap\" pos=\"" << V3(len, 0.0, 0.0) << "\">\n";
    w << Indent(depth + 1) << "<joint name=\"tape_endcap_hinge\" stiffness=\""
      << MjcfNumber(k_clamp) << "\" damping=\"" << MjcfNumber(beta * k_clamp) << "\"/>\n";
    const double inertia = seg_mass * len * len / 12.0;
    w << Indent(depth + 1) << "<inertial pos=\"" << V3(0.5 * len, 0.0, 0.0) << "\" mass=\""
      << MjcfNumber(seg_mass) << "\" diaginertia=\"" << V3(inertia, inertia, inertia) << "\"/>\n";
    w << Indent(depth) << "</body>\n";
  }
  for (int i = n - 1; i >= 0; --i) w << Indent(i) << "</body>\n";
  if (clamped) {
    jaw("tape_clamp_far", x_far + 0.015);
    w << "    <site name=\"tape_far_clamp_anchor\" class=\"tape\" pos=\""
      << V3(x_far, 0.0, z_axis - kClampAnchorDepth_m) << "\"/>\n";
  }

  if (!clamped) {
    const double z_base = z_axis - p.support_spring_length_m;
    w << "    <body name=\"tape_stage\" mocap=\"true\" pos=\"" << V3(x_far, 0.0, z_base) << "\">\n";
    w << "      <site name=\"tape_spring_base\" class=\"tape\" pos=\"0 0 0\"/>\n";
    w << "      <geom name=\"tape_stage\" class=\"tape\" type=\"box\" material=\"tape_clamp\" "
         "size=\"0.02 0.02 0.005\" pos=\"0 0 -0.005\"/>\n";
    w << "    </body>\n";
    f.stage_mocap_body = "tape_stage";
    f.tendon = "    <spatial name=\"tape_support_spring\" stiffness=\"" +
               MjcfNumber(p.support_stiffness_N_per_m) + "\" damping=\"" +
               MjcfNumber(p.support_damping_N_s_per_m) + "\" springlength=\"" +
               MjcfNumber(p.support_spring_length_m) +
               "\" width=\"0.002\" material=\"tape_spring\">\n"
               "      <site site=\"tape_tip\"/>\n"
               "      <site site=\"tape_spring_base\"/>\n"
               "    </spatial>\n";
    f.sensor = "    <tendonpos name=\"tape_spring_length\" tendon=\"tape_support_spring\"/>\n";
  } else {
    // The far clamp: the jaw's angle (the sum of every hinge angle, the end cap's included)
    // and the tape end's height (its distance to an anchor far below) are held at their
    // values in the straight tape; the end stays free to slide along the tape.
    std::string angle = "    <fixed name=\"tape_far_clamp_angle\" group=\"3\">\n";
    for (int i = 0; i < n; ++i)
      angle += "      <joint joint=\"tape_hinge" + std::to_string(i) + "\" coef=\"1\"/>\n";
    angle += "      <joint joint=\"tape_endcap_hinge\" coef=\"1\"/>\n    </fixed>\n";
    f.tendon = angle +
               "    <spatial name=\"tape_far_clamp_height\" group=\"3\" rgba=\"0 0 0 0\">\n"
               "      <site site=\"tape_tip\"/>\n"
               "      <site site=\"tape_far_clamp_anchor\"/>\n"
               "    </spatial>\n";
    const std::string sol =
        "\" polycoef=\"0 0 0 0 0\" solref=\"" + MjcfNumber(p.clamp_timeconst_s) + " 1\" solimp=\"" +
        MjcfNumber(kClampImpedance) + " " + MjcfNumber(kClampImpedance) + " 0.001\"/>\n";
    f.equality = "    <tendon name=\"tape_far_clamp_angle\" tendon1=\"tape_far_clamp_angle" + sol +
                 "    <tendon name=\"tape_far_clamp_height\" tendon1=\"tape_far_clamp_height" + sol;
  }
  f.sensor += "    <framepos name=\"tape_tip_pos\" objtype=\"site\" objname=\"tape_tip\"/>\n";
  w.flush();
  f.worldbody = w.str();

  std::ostringstream c;
  for (const std::string& tool : tool_geoms)
    for (int i = 0; i < n; ++i)
      c << "    <pair name=\"tape_" << tool << "_" << i << "\" geom1=\"" << tool
        << "\" geom2=\"tape_seg" << i << "\" condim=\"3\" friction=\""
        << MjcfNumber(p.contact_friction) << " " << MjcfNumber(p.contact_friction)
        << " 0.005 0.0001 0.0001\" solref=\"" << MjcfNumber(p.contact_timeconst_s)
        << " 1\" solimp=\"" << MjcfNumber(p.contact_impedance) << " "
        << MjcfNumber(p.contact_impedance) << " 0.001\"/>\n";
  f.contact = c.str();
  return f;
}

std::string StandaloneTapeMjcf(const MjcfFragment& f, const StandaloneOptions& o) {
  auto section = [](const char* tag, const std::string& a, const std::string& b) {
    if (a.empty() && b.empty()) return std::string();
    return std::string("  <") + tag + ">\n" + a + b + "  </" + tag + ">\n";
  };
  std::string xml = "<mujoco model=\"forcebench-tape\">\n";
  xml += "  <compiler angle=\"radian\" inertiafromgeom=\"true\"/>\n";
  xml += "  <option timestep=\"" + MjcfNumber(o.timestep_s) + "\" integrator=\"" + o.integrator +
         "\" gravity=\"" + (o.gravity ? "0 0 -9.81" : "0 0 0") + "\"/>\n";
  xml += "  <size nconmax=\"100\" njmax=\"400\"/>\n";
  xml += section("asset", f.asset, "");
  xml += section("default", f.defaults, "");
  xml += section(
      "worldbody",
      "    <light name=\"tape_key\" pos=\"0 -0.6 0.8\" dir=\"0 0.6 -0.8\"/>\n" + f.worldbody,
      o.extra_worldbody);
  xml += section("contact", f.contact, "");
  xml += section("tendon", f.tendon, "");
  xml += section("equality", f.equality, "");
  xml += section("actuator", f.actuator, "");
  xml += section("sensor", f.sensor, "");
  xml += "</mujoco>\n";
  return xml;
}

TapeBinding::TapeBinding(const mjModel* m, const TapeParams& p, const std::string& model_name)
    : params_(p) {
  for (int i = 0; i < p.segments; ++i) {
    const std::string name = "tape_seg" + std::to_string(i);
    bodies_.push_back(RequireId(m, mjOBJ_BODY, name.c_str(), model_name));
    geoms_.push_back(RequireId(m, mjOBJ_GEOM, name.c_str(), model_name));
    const std::string hinge = "tape_hinge" + std::to_string(i);
    hinges_.push_back(RequireId(m, mjOBJ_JOINT, hinge.c_str(), model_name));
  }
  if (p.support != TapeSupport::kClamped) {
    const int stage = RequireId(m, mjOBJ_BODY, "tape_stage", model_name);
    stage_mocap_ = m->body_mocapid[stage];
    stage_rest_z_m_ = m->body_pos[3 * stage + 2];
  }
}

void TapeBinding::BeforeStep(mjData* d, double t_s) const {
  if (params_.support != TapeSupport::kMovingElastic || stage_mocap_ < 0) return;
  d->mocap_pos[3 * stage_mocap_ + 2] = StageZ(t_s);
}

int TapeBinding::SegmentBody(double x_rest_m, double* offset_m) const {
  const double len = params_.SegmentLength_m();
  const double s = std::clamp(x_rest_m - params_.clamp_x_m, 0.0, params_.length_m);
  const int i = std::min(params_.segments - 1, static_cast<int>(std::floor(s / len)));
  if (offset_m) *offset_m = s - i * len;
  return bodies_[i];
}

void TapeBinding::MaterialPoint(const mjData* d, double x_rest_m, mjtNum out[3]) const {
  double offset = 0.0;
  const int b = SegmentBody(x_rest_m, &offset);
  const mjtNum local[3] = {offset, 0.0, 0.0};
  mju_rotVecMat(out, local, d->xmat + 9 * b);
  mju_addTo3(out, d->xpos + 3 * b);
}

double TapeBinding::TopSurfaceZ(const mjData* d, double x_m) const {
  // Walk the segments: find the one whose deformed span covers x and intersect its top face.
  const double len = params_.SegmentLength_m();
  const double half_h = 0.5 * params_.thickness_m;
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const mjtNum* R = d->xmat + 9 * bodies_[i];
    const mjtNum* p0 = d->xpos + 3 * bodies_[i];
    // Body x axis (along the segment) is column 0 of R; z axis column 2.
    const double ax = R[0], az = R[6], nx = R[2], nz = R[8];
    const double x_start = p0[0] + half_h * nx, x_end = x_start + len * ax;
    const bool last = i + 1 == bodies_.size();
    if (x_m < x_end || last) {
      const double s = std::clamp((x_m - x_start) / (len * ax), 0.0, 1.0);
      return p0[2] + half_h * nz + s * len * az;
    }
  }
  return params_.top_z_m;
}

}  // namespace fb
