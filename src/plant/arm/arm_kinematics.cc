#include "plant/arm/arm_kinematics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/text.h"

namespace fb {
namespace {

Point2 Rotate(double a, const Point2& p) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * p.x - s * p.z, s * p.x + c * p.z};
}

// d/da of a point turned by a about −y: the point turned a further quarter turn.
Point2 Perp(const Point2& v) { return {-v.z, v.x}; }

double Wrap(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace

ArmKinematics::ArmKinematics(const ArmGeometry& g, const ArmLimits& limits) : g_(g), lim_(limits) {
  l2_ = std::hypot(g.roller.x, g.roller.z);
  phi_ = std::atan2(g.roller.z, g.roller.x);
  const double l1 = g.link1_m, c = std::cos(lim_.elbow_margin_rad);
  reach_max_ = std::sqrt(l1 * l1 + l2_ * l2_ + 2.0 * l1 * l2_ * c);
  reach_min_ = std::sqrt(std::max(0.0, l1 * l1 + l2_ * l2_ - 2.0 * l1 * l2_ * c));
}

Point2 ArmKinematics::Elbow(const JointAngles& q) const {
  return {g_.shoulder.x + g_.link1_m * std::cos(q.q1), g_.shoulder.z + g_.link1_m * std::sin(q.q1)};
}

Point2 ArmKinematics::RollerAxis(const JointAngles& q) const {
  const Point2 e = Elbow(q), r = Rotate(q.q1 + q.q2, g_.roller);
  return {e.x + r.x, e.z + r.z};
}

Point2 ArmKinematics::ContactPoint(const JointAngles& q) const {
  const Point2 a = RollerAxis(q);
  return {a.x, a.z - g_.roller_radius_m};
}

double ArmKinematics::Tilt(const JointAngles& q) const { return Wrap(q.q1 + q.q2); }

void ArmKinematics::Jacobian(const JointAngles& q, double J[2][2]) const {
  const Point2 a = RollerAxis(q), e = Elbow(q);
  const Point2 c1 = Perp({a.x - g_.shoulder.x, a.z - g_.shoulder.z});
  const Point2 c2 = Perp({a.x - e.x, a.z - e.z});
  J[0][0] = c1.x;
  J[0][1] = c2.x;
  J[1][0] = c1.z;
  J[1][1] = c2.z;
}

IkSolution ArmKinematics::Solve(double x_m, double z_m) const {
  IkSolution sol;
  if (!std::isfinite(x_m) || !std::isfinite(z_m)) {
    sol.status = IkStatus::kNotFinite;
    return sol;
  }
  const double cx = x_m - g_.shoulder.x, cz = z_m + g_.roller_radius_m - g_.shoulder.z;
  const double l1 = g_.link1_m;
  const double d2 = cx * cx + cz * cz;
  const double c2 = (d2 - l1 * l1 - l2_ * l2_) / (2.0 * l1 * l2_);
  const double c_margin = std::cos(lim_.elbow_margin_rad);
  if (c2 > c_margin) {
    sol.status = IkStatus::kTooFar;
    return sol;
  }
  if (c2 < -c_margin) {
    sol.status = IkStatus::kTooClose;
    return sol;
  }
  const double q2e = -std::acos(c2);  // elbow-up branch
  sol.q.q1 = std::atan2(cz, cx) - std::atan2(l2_ * std::sin(q2e), l1 + l2_ * std::cos(q2e));
  sol.q.q2 = q2e - phi_;
  if (std::fabs(Tilt(sol.q)) > lim_.max_tilt_rad) sol.status = IkStatus::kTooTilted;
  return sol;
}

std::string ArmKinematics::Explain(IkStatus s, double x_m, double z_m) const {
  std::string where = "(x, z) = (" + ShortNumber(x_m) + ", " + ShortNumber(z_m) + ") m";
  const double d = std::hypot(x_m - g_.shoulder.x, z_m + g_.roller_radius_m - g_.shoulder.z);
  const std::string from = " from the shoulder at (" + ShortNumber(g_.shoulder.x) + ", " +
                           ShortNumber(g_.shoulder.z) + ") m; with the elbow at least " +
                           ShortNumber(lim_.elbow_margin_rad) + " rad (elbow_margin_rad) from ";
  switch (s) {
    case IkStatus::kOk:
      return where + " is reachable";
    case IkStatus::kNotFinite:
      return where + " is not a finite point";
    case IkStatus::kTooFar:
      return where + " puts the roller axis " + ShortNumber(d) + " m" + from +
             "straight the arm reaches at most " + ShortNumber(reach_max_) + " m";
    case IkStatus::kTooClose:
      return where + " puts the roller axis " + ShortNumber(d) + " m" + from +
             "folded the arm reaches no closer than " + ShortNumber(reach_min_) + " m";
    case IkStatus::kTooTilted: {
      IkSolution sol = Solve(x_m, z_m);
      return where + " needs the tool tilted " + ShortNumber(Tilt(sol.q)) +
             " rad from the vertical; at most ±" + ShortNumber(lim_.max_tilt_rad) +
             " rad (max_tool_tilt_rad) is allowed";
    }
  }
  return where;
}

std::optional<ReachViolation> CheckColumn(const ArmKinematics& k, double x_m, double z_lo_m,
                                          double z_hi_m, double step_m) {
  const double span = z_hi_m - z_lo_m;
  const int n = std::max(1, static_cast<int>(std::ceil(span / step_m)));
  for (int i = 0; i <= n; ++i) {
    const double z = z_lo_m + span * i / n;
    const IkSolution sol = k.Solve(x_m, z);
    if (sol.status != IkStatus::kOk) return ReachViolation{sol.status, x_m, z};
  }
  return std::nullopt;
}

ArmDynamics::ArmDynamics(const ArmGeometry& g, std::vector<ArmBody> bodies)
    : g_(g), bodies_(std::move(bodies)) {}

void ArmDynamics::GravityTorque(const JointAngles& q, double g_m_per_s2, double tau[2]) const {
  // The torque that holds a point mass is m g times its lever arm along x from the joint.
  tau[0] = tau[1] = 0.0;
  const Point2 e = Rotate(q.q1, {g_.link1_m, 0.0});
  for (const ArmBody& b : bodies_) {
    if (b.link == 1) {
      tau[0] += b.mass_kg * g_m_per_s2 * Rotate(q.q1, b.com).x;
    } else {
      const double x2 = Rotate(q.q1 + q.q2, b.com).x;
      tau[0] += b.mass_kg * g_m_per_s2 * (e.x + x2);
      tau[1] += b.mass_kg * g_m_per_s2 * x2;
    }
  }
}

void ArmDynamics::MassMatrix(const JointAngles& q, double M[2][2]) const {
  M[0][0] = M[0][1] = M[1][0] = M[1][1] = 0.0;
  const Point2 e = Rotate(q.q1, {g_.link1_m, 0.0});
  for (const ArmBody& b : bodies_) {
    // Linear Jacobian columns of the centre of mass, and the angular one (1, 0) or (1, 1).
    Point2 c1, c2;
    double w2 = 0.0;
    if (b.link == 1) {
      c1 = Perp(Rotate(q.q1, b.com));
    } else {
      const Point2 v2 = Rotate(q.q1 + q.q2, b.com);
      c1 = Perp({e.x + v2.x, e.z + v2.z});
      c2 = Perp(v2);
      w2 = 1.0;
    }
    M[0][0] += b.mass_kg * (c1.x * c1.x + c1.z * c1.z) + b.inertia_kg_m2;
    M[0][1] += b.mass_kg * (c1.x * c2.x + c1.z * c2.z) + b.inertia_kg_m2 * w2;
    M[1][1] += b.mass_kg * (c2.x * c2.x + c2.z * c2.z) + b.inertia_kg_m2 * w2 * w2;
  }
  M[1][0] = M[0][1];
}

}  // namespace fb
