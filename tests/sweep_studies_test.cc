// The three committed studies (scenarios/sweeps/), each reduced to a handful of points: the
// files load as committed, only their axes are cut down, and the summary holds the values the
// full studies rest on.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace fb {
namespace {

using json = nlohmann::json;

// The study file with its axes replaced (and, for random sweeps, fewer samples), written into
// a temporary folder with its base paths made absolute; runs it and returns summary.json.
json RunReduced(const std::string& study, const json& axes_values, int samples = 0,
                const json& only = nullptr) {
  json j = json::parse(test::ReadFile(test::SourceDir() + "/scenarios/sweeps/" + study + ".json"));
  for (json& b : j["base"]) {
    b["file"] = test::SourceDir() + "/scenarios/sweeps/" + b["file"].get<std::string>();
    if (!only.is_null()) b["only"] = only;
  }
  for (json& a : j["axes"])
    if (axes_values.contains(a["name"].get<std::string>())) {
      a.erase("range");
      a["values"] = axes_values[a["name"].get<std::string>()];
    }
  if (samples > 0) j["samples"] = samples;
  const std::string dir = test::TempDir("study-" + study);
  test::WriteFile(dir + "/" + study + ".json", j.dump(2));
  const auto r = test::RunCli("sweep '" + dir + "/" + study + ".json' -j 2 -q --out '" + dir + "'");
  EXPECT_LE(r.exit_code, 1) << r.err;
  return json::parse(test::ReadFile(dir + "/" + study + "/summary.json"));
}

const json& Row(const json& s, const std::string& name) {
  for (const json& r : s["tasks"])
    if (r["name"] == name) return r;
  ADD_FAILURE() << "no task " << name;
  static const json none;
  return none;
}

TEST(SweepStudies, SigmaMapReduced) {
  // T = 4 ms, b_d = 200: eq. 42 allows σ < 0.444, the discrete loop σ < b_d T/m_d = 0.8.
  const json s =
      RunReduced("sigma-map", {{"T", {0.004}}, {"b_d", {200}}, {"sigma", {0.05, 0.3, 0.9}}});
  ASSERT_EQ(s["tasks"].size(), 3u);
  const std::string base = "sim-slider-plane-ahi-0.05_T0.004_b_d200_sigma";
  EXPECT_NEAR(Row(s, base + "0.05")["metrics"]["sigma_bound"].get<double>(), 0.8 / 1.8, 1e-9);
  // The study's rule is the run's own stability verdict: settled or oscillating (bounded, not
  // growing) is stable. σ = 0.3 holds the slider's friction limit cycle; 0.9 loses contact.
  EXPECT_EQ(Row(s, base + "0.05")["metrics"]["verdict"], "settled");
  EXPECT_EQ(Row(s, base + "0.3")["metrics"]["verdict"], "oscillating");
  EXPECT_EQ(Row(s, base + "0.9")["metrics"]["verdict"], "unstable");
  EXPECT_EQ(Row(s, base + "0.05")["stable"], true);
  EXPECT_EQ(Row(s, base + "0.3")["stable"], true);
  EXPECT_EQ(Row(s, base + "0.9")["stable"], false);
  EXPECT_LT(Row(s, base + "0.3")["metrics"]["max_abs_err_N"].get<double>(), 3.0);
  EXPECT_GT(Row(s, base + "0.9")["metrics"]["max_abs_err_N"].get<double>(), 10.0);
}

TEST(SweepStudies, DahiMapReducedReproducesThePresets) {
  // α = 20 (recip) and 0.2 (exp) with β = 0.03 are the paper-sim presets: the suite's own runs
  // of them (overshoot 6.44 and 6.79 %, plane RMSE 0.0178 N) within those digits.
  const json s = RunReduced("dahi-map", {{"alpha", {0.2, 20}}, {"beta", {0.03}}});
  ASSERT_EQ(s["tasks"].size(), 8u);
  const json& recip = Row(s, "sim-slider-plane-dahi-recip_alpha20_beta0.03")["metrics"];
  const json& exp = Row(s, "sim-slider-plane-dahi-exp_alpha0.2_beta0.03")["metrics"];
  EXPECT_NEAR(recip["overshoot_pct"].get<double>(), 6.44, 0.006);
  EXPECT_NEAR(exp["overshoot_pct"].get<double>(), 6.79, 0.006);
  EXPECT_NEAR(recip["rmse_N"].get<double>(), 0.0178, 0.00006);
  EXPECT_NEAR(exp["rmse_N"].get<double>(), 0.0178, 0.00006);
  EXPECT_NEAR(
      Row(s, "sim-slider-sine-dahi-recip_alpha20_beta0.03")["metrics"]["rmse_N"].get<double>(),
      0.5775, 0.0001);
  // recip with exp's small α winds up like AHI: far more overshoot.
  EXPECT_GT(Row(s, "sim-slider-plane-dahi-recip_alpha0.2_beta0.03")["metrics"]["overshoot_pct"]
                .get<double>(),
            30.0);
}

TEST(SweepStudies, MonteCarloReducedPairsTheSamplesAcrossControllers) {
  const json s = RunReduced("monte-carlo", json::object(), 4, json::array({"*-hi", "*-ahi-0.05"}));
  ASSERT_EQ(s["tasks"].size(), 8u);
  for (int i = 0; i < 4; ++i) {
    const json& hi = s["tasks"][i];
    const json& ahi = s["tasks"][i + 4];
    EXPECT_EQ(hi["axes"], ahi["axes"]);  // the same plant, sensor and target for both
    const double k = hi["axes"]["k_e"].get<double>(), f = hi["axes"]["f_d"].get<double>();
    EXPECT_GE(k, 2000.0);
    EXPECT_LE(k, 8000.0);
    EXPECT_GE(f, 10.0);
    EXPECT_LE(f, 50.0);
    EXPECT_TRUE(hi["axes"]["delay"].is_number_integer());
    EXPECT_EQ(hi["outcome"], "completed");
    // Claim 1 holds on every sample: AHI 0.05 overshoots HI by more than 20 points.
    EXPECT_GT(ahi["metrics"]["overshoot_pct"].get<double>(),
              hi["metrics"]["overshoot_pct"].get<double>() + 20.0)
        << hi["name"];
  }
}

}  // namespace
}  // namespace fb
