// The paper's simulation claims 1-5 (scenarios/paper-sim/claims.json) over a grid of operating
// points, with the scaled presets: f_d 10-60 N, mean plate stiffness 2000-10 000 N/m (the
// ripple kept at 5 % of it), b_d 100-400 N s/m, every other value the suite's. Each point is one
// test (ctest runs them in parallel) that runs the 15 runs of the suite and prints its numbers.
// A claim is asserted wherever the dimensionless groups below say that it holds (NotStated);
// where they say that it does not, the claim's result is printed with the reason, not asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/text.h"
#include "scenario/json_strict.h"
#include "support/suite.h"
#include "support/test_support.h"

namespace fb {
namespace {

struct Point {
  double f_d, k_e, b_d;  // N, N/m (mean), N s/m
};

constexpr double kT = 0.004;         // control period [s]
constexpr double kSigmaHigh = 0.05;  // AHI 0.05 and the DAHI presets' σ_max
constexpr double kToolMass = 1.0;    // the slider's tool [kg]

// Damping ratio of the AHI σ loop on a spring k_e (quasi-static, m_d neglected):
// s² + (k_e/b_d) s + k_e σ/(b_d T) = 0.
double Zeta(const Point& p) { return 0.5 * std::sqrt(p.k_e * kT / (p.b_d * kSigmaHigh)); }
// HI's plane error from the 5 % stiffness ripple grows with b_d f_d / k_e [N s]; below about
// 0.7 it is under the error the sensor noise (0.05 N) gives AHI 0.01.
double RippleGroup(const Point& p) { return p.b_d * p.f_d / p.k_e; }
// The impact: the peak force an approach at f_d/b_d brings into the plate, over f_d.
double ImpactGroup(const Point& p) { return std::sqrt(p.k_e * kToolMass) / p.b_d; }

bool Starts(const std::string& id, const char* prefix) { return id.rfind(prefix, 0) == 0; }

// "" when claim `id` is stated to hold at p; else why it is not.
std::string NotStated(const Point& p, const std::string& id) {
  if (ImpactGroup(p) >= 1.0 && (Starts(id, "1-") || Starts(id, "2-")))
    return "impact: sqrt(k_e m)/b_d = " + NumberText(ImpactGroup(p), 3) + " >= 1";
  if (Zeta(p) < 0.5 && (Starts(id, "3-") || Starts(id, "4-")))
    return "AHI 0.05 underdamped: zeta = " + NumberText(Zeta(p), 3) + " < 0.5";
  if (RippleGroup(p) < 0.7 &&
      (id == "3-tracking-error-falls-with-sigma-plane" || Starts(id, "4-dahi-recip-between-ahi-")))
    return "noise floor: b_d f_d / k_e = " + NumberText(RippleGroup(p), 3) + " < 0.7 N s";
  // recip's σ falls as its own error on the sine grows: with b_d (the sine's force error is
  // about b_d times the surface's normal speed) over f_d (α = 600 N / f_d), and where the σ loop
  // is underdamped.
  if ((p.b_d / p.f_d > 8.0 || Zeta(p) < 0.5) &&
      id == "5-dahi-recip-sigma-rises-while-tracking-sine")
    return "recip on the sine: b_d / f_d = " + NumberText(p.b_d / p.f_d, 3) +
           " > 8 s/m or zeta = " + NumberText(Zeta(p), 3) + " < 0.5";
  return "";
}

void PrintTo(const Point& p, std::ostream* os) {
  *os << "f_d=" << p.f_d << " k_e=" << p.k_e << " b_d=" << p.b_d;
}

std::vector<Point> Grid() {
  std::vector<Point> g;
  for (double f : {10.0, 15.0, 20.0, 25.0, 30.0, 45.0, 60.0}) g.push_back({f, 4000, 200});
  for (double k : {2000.0, 3000.0, 6000.0, 10000.0}) g.push_back({30, k, 200});
  for (double b : {100.0, 150.0, 300.0, 400.0}) g.push_back({30, 4000, b});
  for (double f : {10.0, 60.0})
    for (double k : {2000.0, 10000.0})
      for (double b : {100.0, 400.0}) g.push_back({f, k, b});
  return g;
}

std::string Name(const Point& p) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "f%g_k%g_b%g", p.f_d, p.k_e, p.b_d);
  return buf;
}

std::map<std::string, RunResult> RunSuite(const Point& p,
                                          const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {
      "/task/force_N=" + NumberText(p.f_d, 17),
      "/workpiece/stiffness_N_per_m=" + NumberText(p.k_e, 17),
      "/workpiece/stiffness_amplitude_N_per_m=" + NumberText(0.05 * p.k_e, 17),
      "/control/controller/b_d_N_s_per_m=" + NumberText(p.b_d, 17)};
  sets.insert(sets.end(), more.begin(), more.end());
  std::map<std::string, RunResult> runs;
  for (const char* s : {"plane", "slope", "sine"}) {
    // The paper's five controllers: the claims do not involve the PI baseline (which has no b_d).
    auto r = test::RunAll(test::Load(std::string("scenarios/paper-sim/") + s + ".json", sets,
                                     {"*-hi", "*-ahi-*", "*-dahi-*"}));
    runs.insert(r.begin(), r.end());
  }
  return runs;
}

double M(const std::map<std::string, RunResult>& runs, const std::string& run, const char* ptr) {
  return test::Metric(runs.at("sim-slider-" + run), ptr);
}

class PresetRange : public ::testing::TestWithParam<Point> {};

TEST_P(PresetRange, ClaimsHoldWhereStated) {
  const Point p = GetParam();
  const auto runs = RunSuite(p);
  ASSERT_EQ(runs.size(), 15u);
  for (const auto& [name, r] : runs) {
    EXPECT_EQ(r.outcome, Outcome::kCompleted) << name;
    EXPECT_EQ(r.metrics["stability"]["verdict"], "settled") << name;
  }
  const char* const ov = "/force_true/contact/overshoot_pct";
  const char* const rmse = "/force_true/tracking/rmse_N";
  const char* const sig_a = "/telemetry/sigma/approach/mean";
  const char* const sig_t = "/telemetry/sigma/tracking/mean";
  std::printf(
      "point f_d=%g k_e=%g b_d=%g | zeta=%.3f b_d*f_d/k_e=%.3g sqrt(k_e m)/b_d=%.3g "
      "b_d/f_d=%.3g\n",
      p.f_d, p.k_e, p.b_d, Zeta(p), RippleGroup(p), ImpactGroup(p), p.b_d / p.f_d);
  std::printf("  overshoot %%  hi %.2f  ahi-0.01 %.2f  ahi-0.05 %.2f  recip %.2f  exp %.2f\n",
              M(runs, "plane-hi", ov), M(runs, "plane-ahi-0.01", ov), M(runs, "plane-ahi-0.05", ov),
              M(runs, "plane-dahi-recip", ov), M(runs, "plane-dahi-exp", ov));
  for (const char* s : {"plane", "slope", "sine"}) {
    const std::string x = s;
    std::printf(
        "  rmse %-5s  hi %.4f  ahi-0.01 %.4f  ahi-0.05 %.4f  recip %.4f  exp %.4f N"
        "  | sigma recip %.4f/%.4f exp %.4f/%.4f (approach/tracking)\n",
        s, M(runs, x + "-hi", rmse), M(runs, x + "-ahi-0.01", rmse), M(runs, x + "-ahi-0.05", rmse),
        M(runs, x + "-dahi-recip", rmse), M(runs, x + "-dahi-exp", rmse),
        M(runs, x + "-dahi-recip", sig_a), M(runs, x + "-dahi-recip", sig_t),
        M(runs, x + "-dahi-exp", sig_a), M(runs, x + "-dahi-exp", sig_t));
  }
  const gate::Claims claims = gate::ParseClaims(
      LoadStrictJsonFile(test::SourceDir() + "/scenarios/paper-sim/claims.json"), "claims.json");
  const auto rows = gate::EvaluateClaims(claims, test::ToRunSet(runs));
  ASSERT_EQ(rows.size(), 36u);
  int held = 0, failed = 0, not_stated = 0;
  for (const gate::ClaimRow& r : rows) {
    const std::string why = NotStated(p, r.id);
    const bool pass = r.verdict == gate::Verdict::kPass;
    if (!why.empty()) {
      ++not_stated;
      std::printf("  not stated (%s): %s %s (%s)\n", pass ? "holds" : "fails", r.id.c_str(),
                  why.c_str(), r.values.c_str());
      continue;
    }
    pass ? ++held : ++failed;
    EXPECT_TRUE(pass) << Name(p) << ": " << r.id << ": " << r.text << ": " << r.values;
  }
  std::printf("  claims: %d stated and holding, %d stated and failing, %d not stated\n", held,
              failed, not_stated);
  std::fflush(stdout);
}

INSTANTIATE_TEST_SUITE_P(Grid, PresetRange, ::testing::ValuesIn(Grid()),
                         [](const auto& info) { return Name(info.param); });

// The paper's point is inside every stated range: all 36 claims are asserted there.
TEST(PresetRangeRules, EveryClaimIsStatedAtThePapersPoint) {
  const gate::Claims claims = gate::ParseClaims(
      LoadStrictJsonFile(test::SourceDir() + "/scenarios/paper-sim/claims.json"), "claims.json");
  for (const gate::Claim& c : claims.claims)
    EXPECT_EQ(NotStated({30, 4000, 200}, c.id), "") << c.id;
}

// Without the scaling (α and β as derived for 30 N) exp winds up at f_d = 20 N: the overshoot the
// scaled preset removes (claim 2).
TEST(PresetRangeRules, UnscaledExpOvershootsAtTwentyNewtons) {
  const auto runs =
      test::RunAll(test::Load("scenarios/paper-sim/plane.json",
                              {"/task/force_N=20", "/variants/4/control/controller/alpha_per_N=0.2",
                               "/variants/4/control/controller/beta_s_per_N=0.03"},
                              {"*-hi", "*-ahi-0.05", "*-dahi-exp"}));
  const auto scaled = test::RunAll(
      test::Load("scenarios/paper-sim/plane.json", {"/task/force_N=20"}, {"*-dahi-exp"}));
  const char* const ov = "/force_true/contact/overshoot_pct";
  const double hi = M(runs, "plane-hi", ov), ahi = M(runs, "plane-ahi-0.05", ov);
  const double fixed = M(runs, "plane-dahi-exp", ov), follows = M(scaled, "plane-dahi-exp", ov);
  std::printf("f_d = 20 N: HI %.2f %%, AHI 0.05 %.2f %%, exp unscaled %.2f %%, scaled %.2f %%\n",
              hi, ahi, fixed, follows);
  EXPECT_GT(fixed - hi, 0.25 * (ahi - hi));    // claim 2 fails
  EXPECT_LT(follows - hi, 0.25 * (ahi - hi));  // and holds with the scaled preset
  EXPECT_NEAR(fixed, 23.10, 0.01);
}

}  // namespace
}  // namespace fb
