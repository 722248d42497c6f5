// The arm's planar kinematics and rigid-body terms (src/plant/arm/arm_kinematics.h), without
// MuJoCo: IK against FK over the workspace, the reach and tilt limits by message, the Jacobian,
// gravity and the mass matrix against independent formulas.
#include "plant/arm/arm_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fb {
namespace {

// The geometry of models/arm.xml (tests/arm_plant_test.cc checks the plant reads the same).
ArmGeometry ModelGeometry() {
  ArmGeometry g;
  g.shoulder = {-0.3, -0.28};
  g.link1_m = 0.4;
  g.roller = {0.4, -0.1};
  g.roller_radius_m = 0.02;
  return g;
}

double AngleDiff(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

TEST(ArmKinematics, IkRoundTripsFkToOneNanometreOverTheWorkspace) {
  // No tilt limit, so that the whole annulus the elbow margin allows is sampled.
  const ArmKinematics k(ModelGeometry(), {0.05, M_PI});
  int solved = 0;
  double worst = 0.0;
  for (double x = -1.2; x <= 1.2; x += 0.01)
    for (double z = -1.2; z <= 1.2; z += 0.01) {
      const IkSolution s = k.Solve(x, z);
      if (s.status != IkStatus::kOk) continue;
      ++solved;
      const Point2 p = k.ContactPoint(s.q);
      worst = std::max(worst, std::hypot(p.x - x, p.z - z));
    }
  std::printf("IK -> FK over %d reachable grid points: worst error %.3g m\n", solved, worst);
  EXPECT_GT(solved, 15000);
  EXPECT_LT(worst, 1e-9);
}

TEST(ArmKinematics, FkThenIkRecoversTheJointAnglesOnTheElbowUpBranch) {
  const ArmKinematics k(ModelGeometry(), {0.05, M_PI});
  const double phi = std::atan2(-0.1, 0.4);  // the roller's angle in link 2's frame
  double worst = 0.0;
  for (double q1 = -3.0; q1 <= 3.0; q1 += 0.05)
    for (double q2e = -M_PI + 0.06; q2e <= -0.06; q2e += 0.05) {
      const JointAngles q{q1, q2e - phi};
      const Point2 p = k.ContactPoint(q);
      const IkSolution s = k.Solve(p.x, p.z);
      ASSERT_EQ(s.status, IkStatus::kOk) << q1 << " " << q2e;
      worst =
          std::max({worst, std::fabs(AngleDiff(s.q.q1, q.q1)), std::fabs(AngleDiff(s.q.q2, q.q2))});
    }
  EXPECT_LT(worst, 1e-9);
}

TEST(ArmKinematics, TheWorkingPoseIsLinkOneUpLinkTwoForwardToolVertical) {
  const ArmKinematics k(ModelGeometry(), ArmLimits{});
  const IkSolution s = k.Solve(0.1, 0.0);
  ASSERT_EQ(s.status, IkStatus::kOk);
  EXPECT_NEAR(s.q.q1, M_PI / 2, 1e-12);
  EXPECT_NEAR(s.q.q2, -M_PI / 2, 1e-12);
  EXPECT_NEAR(k.Tilt(s.q), 0.0, 1e-12);
  // Along the default path (x from 0 to 0.2 m, z within 20 mm of the surface) the tool stays
  // within 5 degrees of vertical: link 2 turns by about dz / 0.4 m.
  double worst = 0.0;
  for (double x = 0.0; x <= 0.2; x += 0.01)
    for (double z : {-0.02, 0.0, 0.02}) {
      const IkSolution t = k.Solve(x, z);
      ASSERT_EQ(t.status, IkStatus::kOk);
      worst = std::max(worst, std::fabs(k.Tilt(t.q)));
    }
  std::printf("largest tool tilt over the default path: %.4f rad\n", worst);
  EXPECT_LT(worst, 5.0 * M_PI / 180.0);
}

TEST(ArmKinematics, UnreachablePointsSayWhy) {
  const ArmKinematics k(ModelGeometry(), ArmLimits{});
  const IkSolution far = k.Solve(0.9, 0.0);
  EXPECT_EQ(far.status, IkStatus::kTooFar);
  const std::string why_far = k.Explain(far.status, 0.9, 0.0);
  EXPECT_NE(why_far.find("(x, z) = (0.9, 0) m"), std::string::npos) << why_far;
  EXPECT_NE(why_far.find("reaches at most 0.8"), std::string::npos) << why_far;

  const IkSolution close = k.Solve(-0.3, -0.3);
  EXPECT_EQ(close.status, IkStatus::kTooClose);
  EXPECT_NE(k.Explain(close.status, -0.3, -0.3).find("no closer than"), std::string::npos);

  EXPECT_EQ(k.Solve(NAN, 0.0).status, IkStatus::kNotFinite);
  EXPECT_EQ(k.Solve(0.0, INFINITY).status, IkStatus::kNotFinite);
  EXPECT_NE(k.Explain(IkStatus::kNotFinite, NAN, 0.0).find("not a finite"), std::string::npos);

  // Far below the shoulder the arm reaches only with the tool turned well away from vertical.
  const IkSolution tilted = k.Solve(0.0, -0.7);
  EXPECT_EQ(tilted.status, IkStatus::kTooTilted);
  const std::string why_tilt = k.Explain(tilted.status, 0.0, -0.7);
  EXPECT_NE(why_tilt.find("tilted"), std::string::npos) << why_tilt;
  EXPECT_NE(why_tilt.find("at most ±0.35 rad (max_tool_tilt_rad)"), std::string::npos) << why_tilt;
}

TEST(ArmKinematics, CheckColumnFindsTheFirstUnreachableHeight) {
  const ArmKinematics k(ModelGeometry(), {0.2, M_PI});
  EXPECT_FALSE(CheckColumn(k, 0.1, -0.06, 0.06, 1e-3).has_value());
  const auto v = CheckColumn(k, 0.1, -0.06, 0.6, 1e-3);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->status, IkStatus::kTooFar);
  EXPECT_GT(v->z_m, 0.06);
  EXPECT_EQ(k.Solve(v->x_m, v->z_m - 1e-3).status, IkStatus::kOk);  // the sample before it
}

TEST(ArmKinematics, JacobianMatchesFiniteDifferences) {
  const ArmKinematics k(ModelGeometry(), ArmLimits{});
  for (const JointAngles q : {JointAngles{1.57, -1.57}, JointAngles{1.2, -1.9}, {0.3, -0.4}}) {
    double J[2][2];
    k.Jacobian(q, J);
    const double h = 1e-6;
    for (int j = 0; j < 2; ++j) {
      JointAngles a = q, b = q;
      (j == 0 ? a.q1 : a.q2) += h;
      (j == 0 ? b.q1 : b.q2) -= h;
      const Point2 pa = k.ContactPoint(a), pb = k.ContactPoint(b);
      EXPECT_NEAR(J[0][j], (pa.x - pb.x) / (2 * h), 1e-8);
      EXPECT_NEAR(J[1][j], (pa.z - pb.z) / (2 * h), 1e-8);
    }
  }
}

// Two point masses at the link ends: the textbook two-link arm.
TEST(ArmDynamics, MatchesTheTextbookTwoLinkArm) {
  ArmGeometry g;
  g.link1_m = 0.4;
  const double l2 = 0.35, m1 = 2.0, m2 = 1.5, grav = 9.81;
  const ArmDynamics dyn(g, {ArmBody{1, {0.4, 0.0}, m1, 0.0}, ArmBody{2, {l2, 0.0}, m2, 0.0}});
  for (const JointAngles q : {JointAngles{0.0, 0.0}, JointAngles{1.57, -1.57}, {0.7, -2.2}}) {
    double M[2][2], tau[2];
    dyn.MassMatrix(q, M);
    dyn.GravityTorque(q, grav, tau);
    const double c2 = std::cos(q.q2), l1 = 0.4;
    EXPECT_NEAR(M[0][0], m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2), 1e-12);
    EXPECT_NEAR(M[0][1], m2 * (l2 * l2 + l1 * l2 * c2), 1e-12);
    EXPECT_NEAR(M[1][0], M[0][1], 0.0);
    EXPECT_NEAR(M[1][1], m2 * l2 * l2, 1e-12);
    const double c1 = std::cos(q.q1), c12 = std::cos(q.q1 + q.q2);
    EXPECT_NEAR(tau[0], (m1 + m2) * grav * l1 * c1 + m2 * grav * l2 * c12, 1e-12);
    EXPECT_NEAR(tau[1], m2 * grav * l2 * c12, 1e-12);
  }
}

// Off-axis centres of mass and rotational inertia: gravity is the gradient of the potential
// energy, and the mass matrix gives the kinetic energy of a finite-difference motion.
TEST(ArmDynamics, GravityIsThePotentialGradientAndMassMatrixTheKineticEnergy) {
  const ArmGeometry g = ModelGeometry();
  const std::vector<ArmBody> bodies = {
      {1, {0.15, 0.01}, 3.0, 0.05}, {2, {0.2, 0.0}, 2.0, 0.03}, {2, {0.4, -0.04}, 1.0, 0.002}};
  const ArmDynamics dyn(g, bodies);
  auto com = [&](const JointAngles& q, const ArmBody& b) {
    const double a = b.link == 1 ? q.q1 : q.q1 + q.q2;
    Point2 p{std::cos(a) * b.com.x - std::sin(a) * b.com.z,
             std::sin(a) * b.com.x + std::cos(a) * b.com.z};
    if (b.link == 2) {
      p.x += g.link1_m * std::cos(q.q1);
      p.z += g.link1_m * std::sin(q.q1);
    }
    return p;
  };
  auto potential = [&](const JointAngles& q) {
    double v = 0.0;
    for (const ArmBody& b : bodies) v += b.mass_kg * 9.81 * com(q, b).z;
    return v;
  };
  const JointAngles q{1.3, -1.7};
  double tau[2], M[2][2];
  dyn.GravityTorque(q, 9.81, tau);
  dyn.MassMatrix(q, M);
  const double h = 1e-6;
  EXPECT_NEAR(tau[0], (potential({q.q1 + h, q.q2}) - potential({q.q1 - h, q.q2})) / (2 * h), 1e-7);
  EXPECT_NEAR(tau[1], (potential({q.q1, q.q2 + h}) - potential({q.q1, q.q2 - h})) / (2 * h), 1e-7);
  // Kinetic energy of the velocity qd, from the bodies' finite-difference velocities.
  const double qd[2] = {0.7, -1.1};
  double ke = 0.0;
  for (const ArmBody& b : bodies) {
    const Point2 a = com({q.q1 + h * qd[0], q.q2 + h * qd[1]}, b);
    const Point2 c = com({q.q1 - h * qd[0], q.q2 - h * qd[1]}, b);
    const double vx = (a.x - c.x) / (2 * h), vz = (a.z - c.z) / (2 * h);
    const double w = b.link == 1 ? qd[0] : qd[0] + qd[1];
    ke += 0.5 * b.mass_kg * (vx * vx + vz * vz) + 0.5 * b.inertia_kg_m2 * w * w;
  }
  const double ke_m =
      0.5 * (M[0][0] * qd[0] * qd[0] + 2 * M[0][1] * qd[0] * qd[1] + M[1][1] * qd[1] * qd[1]);
  EXPECT_NEAR(ke_m, ke, 1e-8);
}

}  // namespace
}  // namespace fb
