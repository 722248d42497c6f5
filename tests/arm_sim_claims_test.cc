// The paper's simulation claims (SPEC §10, claims 1-5) on the arm suite scenarios/arm-sim/,
// with the same criteria as tests/paper_claims_test.cc uses for the slider, and the two suites'
// headline numbers printed side by side.
#include <gtest/gtest.h>

#include <cstdio>

#include "plant/mujoco_guard.h"
#include "support/suite.h"

namespace fb {
namespace {

const char* const kSurfaces[] = {"plane", "slope", "sine"};
const char* const kControllers[] = {"hi", "ahi-0.01", "ahi-0.05", "dahi-recip", "dahi-exp"};

// ctest runs every case in its own process, so each suite is simulated only when a case needs it.
class ArmSim : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { delete runs_; }

  static const RunResult& Run(const std::string& s, const std::string& c, const char* plant) {
    if (!runs_) runs_ = new std::map<std::string, RunResult>();
    const std::string key = std::string("sim-") + plant + "-" + s + "-" + c;
    if (!runs_->count(key)) {
      const std::string suite = std::string(plant) == "arm" ? "arm-sim" : "paper-sim";
      for (const char* surface : kSurfaces) {
        auto r = test::RunAll(test::Load("scenarios/" + suite + "/" + surface + ".json"));
        runs_->insert(r.begin(), r.end());
      }
    }
    return runs_->at(key);
  }
  static double M(const std::string& s, const std::string& c, const std::string& ptr,
                  const char* plant = "arm") {
    return test::Metric(Run(s, c, plant), ptr);
  }
  static double Over(const std::string& s, const std::string& c, const char* plant = "arm") {
    return M(s, c, "/force_true/contact/overshoot_pct", plant);
  }
  static double Rmse(const std::string& s, const std::string& c, const char* plant = "arm") {
    return M(s, c, "/force_true/tracking/rmse_N", plant);
  }

  static std::map<std::string, RunResult>* runs_;
};
std::map<std::string, RunResult>* ArmSim::runs_ = nullptr;

TEST_F(ArmSim, EveryRunCompletesWithoutMujocoWarnings) {
  for (const char* s : kSurfaces)
    for (const char* c : kControllers)
      EXPECT_EQ(Run(s, c, "arm").outcome, Outcome::kCompleted) << s << " " << c;
  for (const char* s : kSurfaces)
    for (const char* c : kControllers)
      EXPECT_EQ(Run(s, c, "arm").metrics["stability"]["verdict"], "settled") << s << " " << c;
  EXPECT_EQ(runs_->size(), 15u);
  EXPECT_TRUE(TakeMujocoWarnings().empty());
}

TEST_F(ArmSim, Claim1OvershootGrowsWithSigma) {
  for (const char* s : kSurfaces) {
    EXPECT_LT(Over(s, "hi"), Over(s, "ahi-0.01")) << s;
    EXPECT_LT(Over(s, "ahi-0.01"), Over(s, "ahi-0.05")) << s;
  }
}

TEST_F(ArmSim, Claim2DahiOvershootNearHi) {
  for (const char* s : kSurfaces)
    for (const char* d : {"dahi-recip", "dahi-exp"}) {
      const double hi = Over(s, "hi"), ahi = Over(s, "ahi-0.05"), x = Over(s, d);
      EXPECT_LT(x - hi, 0.25 * (ahi - hi)) << s << " " << d;
      EXPECT_LT(x, 0.5 * ahi) << s << " " << d;
    }
}

TEST_F(ArmSim, Claim3TrackingErrorFallsWithSigma) {
  for (const char* s : kSurfaces) {
    EXPECT_GT(Rmse(s, "hi"), Rmse(s, "ahi-0.01")) << s;
    EXPECT_GT(Rmse(s, "ahi-0.01"), Rmse(s, "ahi-0.05")) << s;
  }
  EXPECT_LT(Rmse("plane", "hi"), Rmse("slope", "hi"));
  EXPECT_LT(Rmse("slope", "hi"), Rmse("sine", "hi"));
}

TEST_F(ArmSim, Claim4DahiTracking) {
  for (const char* s : kSurfaces)
    EXPECT_NEAR(Rmse(s, "dahi-exp"), Rmse(s, "ahi-0.05"), 0.1 * Rmse(s, "ahi-0.05")) << s;
  for (const char* s : {"plane", "slope"}) {
    const double r = Rmse(s, "dahi-recip");
    EXPECT_GE(r, 0.98 * Rmse(s, "ahi-0.05")) << s;
    EXPECT_LE(r, Rmse(s, "ahi-0.01")) << s;
  }
}

TEST_F(ArmSim, Claim5SigmaAdapts) {
  for (const char* s : kSurfaces)
    for (const char* d : {"dahi-recip", "dahi-exp"}) {
      EXPECT_LT(M(s, d, "/telemetry/sigma/approach/mean"), 0.1 * 0.05) << s << " " << d;
      EXPECT_GT(M(s, d, "/telemetry/sigma/tracking/mean"), 0.6 * 0.05) << s << " " << d;
    }
}

// Every claim's ordering is the same on both plants, and the arm's numbers stay near the
// slider's: overshoot within 2 percentage points (+ 10 %), tracking RMSE within 15 % (+ 0.005
// N). The differences come from the arm (see the report and README).
TEST_F(ArmSim, ArmStaysCloseToTheSlider) {
  std::printf("%-6s %-11s %21s %23s %21s\n", "", "", "overshoot % arm/slider",
              "tracking rmse N arm/slider", "max |err| N arm/slider");
  for (const char* s : kSurfaces)
    for (const char* c : kControllers)
      std::printf("%-6s %-11s %9.2f %9.2f %11.4f %11.4f %10.4f %10.4f\n", s, c, Over(s, c),
                  Over(s, c, "slider"), Rmse(s, c), Rmse(s, c, "slider"),
                  M(s, c, "/force_true/tracking/max_abs_err_N"),
                  M(s, c, "/force_true/tracking/max_abs_err_N", "slider"));
  for (const char* s : kSurfaces)
    for (const char* c : kControllers) {
      EXPECT_NEAR(Over(s, c), Over(s, c, "slider"), 2.0 + 0.1 * Over(s, c, "slider"))
          << s << " " << c;
      EXPECT_NEAR(Rmse(s, c), Rmse(s, c, "slider"), 0.005 + 0.15 * Rmse(s, c, "slider"))
          << s << " " << c;
    }
}

}  // namespace
}  // namespace fb
