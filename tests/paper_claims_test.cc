// The paper's simulation claims (SPEC §10, claims 1-5) on the slider suite scenarios/paper-sim/,
// with the numbers compared printed beside each check.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/suite.h"

namespace fb {
namespace {

const char* const kSurfaces[] = {"plane", "slope", "sine"};
const char* const kControllers[] = {"hi", "ahi-0.01", "ahi-0.05", "dahi-recip", "dahi-exp"};

class PaperSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runs_ = new std::map<std::string, RunResult>();
    for (const char* s : kSurfaces) {
      auto r = test::RunAll(test::Load(std::string("scenarios/paper-sim/") + s + ".json"));
      runs_->insert(r.begin(), r.end());
    }
    std::printf("%-8s %-11s %11s %10s %10s %10s\n", "surface", "controller", "overshoot%", "rmse_N",
                "σ_approach", "σ_track");
    for (const char* s : kSurfaces)
      for (const char* c : kControllers)
        std::printf("%-8s %-11s %11.3f %10.5f %10.5f %10.5f\n", s, c, Over(s, c), Rmse(s, c),
                    M(s, c, "/telemetry/sigma/approach/mean"),
                    M(s, c, "/telemetry/sigma/tracking/mean"));
  }
  static void TearDownTestSuite() { delete runs_; }

  static const RunResult& Run(const std::string& surface, const std::string& ctrl) {
    return runs_->at("sim-slider-" + surface + "-" + ctrl);
  }
  static double M(const std::string& s, const std::string& c, const std::string& ptr) {
    return test::Metric(Run(s, c), ptr);
  }
  static double Over(const std::string& s, const std::string& c) {
    return M(s, c, "/force_true/contact/overshoot_pct");
  }
  static double Rmse(const std::string& s, const std::string& c) {
    return M(s, c, "/force_true/tracking/rmse_N");
  }

  static std::map<std::string, RunResult>* runs_;
};
std::map<std::string, RunResult>* PaperSim::runs_ = nullptr;

TEST_F(PaperSim, EveryRunCompletes) {
  for (const auto& [name, r] : *runs_) EXPECT_EQ(r.outcome, Outcome::kCompleted) << name;
  EXPECT_EQ(runs_->size(), 15u);
}

// The suite's runs are results: every one settles (metrics.json stability verdict), the sine
// surface's included, whose error follows the surface beyond the settling band.
TEST_F(PaperSim, EveryRunSettles) {
  for (const auto& [name, r] : *runs_)
    EXPECT_EQ(r.metrics["stability"]["verdict"], "settled")
        << name << ": " << r.metrics["stability"].dump();
}

// Claim 1: contact overshoot grows with σ: AHI 0.05 > AHI 0.01 > HI.
TEST_F(PaperSim, Claim1OvershootGrowsWithSigma) {
  for (const char* s : kSurfaces) {
    std::printf("claim 1 %s: HI %.2f < AHI0.01 %.2f < AHI0.05 %.2f %%\n", s, Over(s, "hi"),
                Over(s, "ahi-0.01"), Over(s, "ahi-0.05"));
    EXPECT_LT(Over(s, "hi"), Over(s, "ahi-0.01")) << s;
    EXPECT_LT(Over(s, "ahi-0.01"), Over(s, "ahi-0.05")) << s;
  }
}

// Claim 2: DAHI's overshoot is close to HI's and well below AHI 0.05's. Stated as: its distance
// from HI is under a quarter of AHI 0.05's distance from HI, and it is under half of AHI 0.05's.
TEST_F(PaperSim, Claim2DahiOvershootNearHi) {
  for (const char* s : kSurfaces)
    for (const char* d : {"dahi-recip", "dahi-exp"}) {
      const double hi = Over(s, "hi"), ahi = Over(s, "ahi-0.05"), x = Over(s, d);
      std::printf("claim 2 %s %s: %.2f %% (HI %.2f, AHI0.05 %.2f)\n", s, d, x, hi, ahi);
      EXPECT_LT(x - hi, 0.25 * (ahi - hi)) << s << " " << d;
      EXPECT_LT(x, 0.5 * ahi) << s << " " << d;
    }
}

// Claim 3: tracking error HI > AHI 0.01 > AHI 0.05 on every surface; HI's grows from plane to
// slope to sine.
TEST_F(PaperSim, Claim3TrackingErrorFallsWithSigma) {
  for (const char* s : kSurfaces) {
    std::printf("claim 3 %s: HI %.4f > AHI0.01 %.4f > AHI0.05 %.4f N\n", s, Rmse(s, "hi"),
                Rmse(s, "ahi-0.01"), Rmse(s, "ahi-0.05"));
    EXPECT_GT(Rmse(s, "hi"), Rmse(s, "ahi-0.01")) << s;
    EXPECT_GT(Rmse(s, "ahi-0.01"), Rmse(s, "ahi-0.05")) << s;
  }
  std::printf("claim 3 HI: plane %.4f < slope %.4f < sine %.4f N\n", Rmse("plane", "hi"),
              Rmse("slope", "hi"), Rmse("sine", "hi"));
  EXPECT_LT(Rmse("plane", "hi"), Rmse("slope", "hi"));
  EXPECT_LT(Rmse("slope", "hi"), Rmse("sine", "hi"));
}

// Claim 4: DAHI exp tracks about as well as AHI 0.05 (within 10 %); DAHI recip lies between
// AHI 0.01 and AHI 0.05 on plane and slope (allowing 2 % below AHI 0.05's error).
TEST_F(PaperSim, Claim4DahiTracking) {
  for (const char* s : kSurfaces) {
    const double e = Rmse(s, "dahi-exp"), a05 = Rmse(s, "ahi-0.05");
    std::printf("claim 4 %s: DAHI exp %.4f vs AHI0.05 %.4f N\n", s, e, a05);
    EXPECT_NEAR(e, a05, 0.1 * a05) << s;
  }
  for (const char* s : {"plane", "slope"}) {
    const double r = Rmse(s, "dahi-recip");
    std::printf("claim 4 %s: AHI0.05 %.4f <= DAHI recip %.4f <= AHI0.01 %.4f N\n", s,
                Rmse(s, "ahi-0.05"), r, Rmse(s, "ahi-0.01"));
    EXPECT_GE(r, 0.98 * Rmse(s, "ahi-0.05")) << s;
    EXPECT_LE(r, Rmse(s, "ahi-0.01")) << s;
  }
}

// Claim 5: DAHI's σ is small while |Δf| is large (the approach, |Δf| = f_d) and rises toward
// σ_max while tracking. Stated as: approach mean < 10 % of σ_max, tracking mean > 60 % of it.
TEST_F(PaperSim, Claim5SigmaAdapts) {
  for (const char* s : kSurfaces)
    for (const char* d : {"dahi-recip", "dahi-exp"}) {
      const double a = M(s, d, "/telemetry/sigma/approach/mean");
      const double t = M(s, d, "/telemetry/sigma/tracking/mean");
      std::printf("claim 5 %s %s: σ approach %.5f, tracking %.5f (σ_max 0.05)\n", s, d, a, t);
      EXPECT_LT(a, 0.1 * 0.05) << s << " " << d;
      EXPECT_GT(t, 0.6 * 0.05) << s << " " << d;
    }
}

}  // namespace
}  // namespace fb
