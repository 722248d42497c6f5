// Planar kinematics and rigid-body terms of the 2-DOF arm, pure math, no MuJoCo.
//
// Frames: the world x-z plane (x along the path, z up). Both hinges turn about −y, so a positive
// angle turns +x towards +z (counter-clockwise with x to the right and z up). q1 is link 1's
// angle from +x, q2 link 2's angle relative to link 1. Link frames: x along the link, origin on
// the joint axis. The tool (flange, sensor, roller) is rigid on link 2, so its orientation follows
// the links: the tool tilt from the vertical is q1 + q2. The roller is a cylinder about y, so its
// lowest point — the commanded point — lies straight below its axis whatever the tilt.
//
// Elbow branch: with the roller axis at (roller_x, roller_z) in link 2's frame, the effective
// second link has length ℓ2 = |(roller_x, roller_z)| and angle q2' = q2 + atan2(roller_z,
// roller_x). The arm works elbow-up, q2' in (−π, 0); ArmLimits keeps q2' a margin away from the
// stretched (0) and folded (−π) singularities and bounds the tool tilt.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fb {

struct JointAngles {
  double q1 = 0.0;  // shoulder [rad]
  double q2 = 0.0;  // elbow, relative to link 1 [rad]
};

struct Point2 {
  double x = 0.0;  // [m]
  double z = 0.0;  // [m]
};

struct ArmGeometry {
  Point2 shoulder;                // joint 1 axis, world [m]
  double link1_m = 0.4;           // joint 1 axis to joint 2 axis [m]
  Point2 roller{0.4, -0.1};       // roller axis in link 2's frame [m]
  double roller_radius_m = 0.02;  // [m]
};

struct ArmLimits {
  double elbow_margin_rad = 0.2;  // least distance of q2' from 0 and from −π
  double max_tilt_rad = 0.35;     // largest |q1 + q2| (tool axis from the vertical)
};

enum class IkStatus { kOk, kNotFinite, kTooFar, kTooClose, kTooTilted };

struct IkSolution {
  IkStatus status = IkStatus::kOk;
  JointAngles q;  // valid when status == kOk
};

class ArmKinematics {
 public:
  ArmKinematics() : ArmKinematics(ArmGeometry{}, ArmLimits{}) {}
  ArmKinematics(const ArmGeometry& g, const ArmLimits& limits);

  Point2 Elbow(const JointAngles& q) const;
  Point2 RollerAxis(const JointAngles& q) const;
  // The roller's lowest point (world) [m].
  Point2 ContactPoint(const JointAngles& q) const;
  // Tool axis from the vertical, wrapped to (−π, π] [rad].
  double Tilt(const JointAngles& q) const;
  // d(contact point)/dq: J[row][col], rows (x, z), columns (q1, q2) [m/rad].
  void Jacobian(const JointAngles& q, double J[2][2]) const;

  // Joint angles that put the roller's lowest point at (x, z) on the elbow-up branch, or why
  // there are none within the limits. Allocates nothing.
  IkSolution Solve(double x_m, double z_m) const;
  // One sentence on why (x, z) failed with status s, e.g. "(0.9, 0) m is 1.3 m from the
  // shoulder; with the elbow 0.2 rad from straight the roller axis reaches at most 0.804 m".
  std::string Explain(IkStatus s, double x_m, double z_m) const;

  const ArmGeometry& geometry() const { return g_; }

 private:
  ArmGeometry g_;
  ArmLimits lim_;
  double l2_, phi_;  // effective second link: length [m], angle offset in link 2's frame [rad]
  double reach_min_, reach_max_;
};

// Where a region of commands first leaves the arm's workspace.
struct ReachViolation {
  IkStatus status = IkStatus::kOk;
  double x_m = 0.0, z_m = 0.0;
};

// Checks the vertical segment x, z in [z_lo, z_hi], sampled at least every step_m (and at both
// ends). Returns the first unreachable point, or nothing.
std::optional<ReachViolation> CheckColumn(const ArmKinematics& k, double x_m, double z_lo_m,
                                          double z_hi_m, double step_m);

// One rigid body of the arm: which link carries it, its centre of mass in that link's frame,
// its mass and its moment of inertia about y through the centre of mass.
struct ArmBody {
  int link = 1;  // 1 or 2
  Point2 com;    // [m]
  double mass_kg = 0.0;
  double inertia_kg_m2 = 0.0;
};

// Gravity torques and the joint-space mass matrix of a set of bodies on the two links: the
// servo's model of the arm (with estimated masses) and, with the true masses, a check of MuJoCo.
class ArmDynamics {
 public:
  ArmDynamics() = default;
  ArmDynamics(const ArmGeometry& g, std::vector<ArmBody> bodies);

  // Joint torques that hold the arm still in gravity g (> 0, along −z) [N·m].
  void GravityTorque(const JointAngles& q, double g_m_per_s2, double tau[2]) const;
  // M(q) [kg·m²].
  void MassMatrix(const JointAngles& q, double M[2][2]) const;
  const std::vector<ArmBody>& bodies() const { return bodies_; }

 private:
  ArmGeometry g_;
  std::vector<ArmBody> bodies_;
};

}  // namespace fb
