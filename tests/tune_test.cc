// forcebench tune: a small problem (DAHI exp on the slider at f_d = 20 N, 1.5 s runs) improves
// on its start, is deterministic whatever the worker count, writes a preset file that agrees
// with tune.json, and bad tune files are refused with one line naming the file and the key.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// tests/data/tune/slider.json with absolute scenario paths (so it can be written elsewhere)
// and the given changes merged in.
json SliderProblem(const json& patch = json::object()) {
  json j = json::parse(test::ReadFile(test::SourceDir() + "/tests/data/tune/slider.json"));
  for (const char* set : {"training", "validation"})
    for (json& r : j[set])
      r["file"] = test::SourceDir() + "/scenarios/paper-sim/" +
                  fs::path(r["file"].get<std::string>()).filename().string();
  j.merge_patch(patch);
  return j;
}

std::string Write(const std::string& dir, const std::string& name, const json& j) {
  const std::string path = dir + "/" + name + ".json";
  test::WriteFile(path, j.dump(2));
  return path;
}

TEST(Tune, ReferenceMatchesTheCode) {
  const auto r = test::RunCli("tune --reference");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, test::ReadFile(test::SourceDir() + "/docs/reference/tune.md"))
      << "docs/reference/tune.md is stale: regenerate with\n"
         "  bash scripts/make_docs_reference.sh";
}

TEST(Tune, ShippedTuneFilesAreValid) {
  for (const char* f : {"tape-exp", "tape-recip"}) {
    const auto r =
        test::RunCli("tune '" + test::SourceDir() + "/scenarios/tune/" + f + ".json' --dry-run");
    ASSERT_EQ(r.exit_code, 0) << f << ": " << r.err;
    EXPECT_NE(r.out.find(": 2 training and 1 validation runs, 2 parameters"), std::string::npos)
        << r.out;
  }
}

TEST(Tune, SmallProblemImprovesOnTheStartAndWritesAPreset) {
  const std::string dir = test::TempDir("tune-small");
  const auto r =
      test::RunCli("tune '" + test::SourceDir() + "/tests/data/tune/slider.json' -j 2 --out '" +
                   dir + "' --write-preset '" + dir + "/copy.json'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // One progress line per batch: the start, six evaluations, the validation.
  EXPECT_NE(r.err.find("tune slider-exp: batch 0: the start"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("tune slider-exp: batch 6:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("tune slider-exp: validation"), std::string::npos) << r.err;
  const json t = json::parse(test::ReadFile(dir + "/slider-exp/tune.json"));
  const double j0 = t["training"]["start"]["objective"], j1 = t["training"]["result"]["objective"];
  // paper-sim's 30 N alpha at 20 N overshoots about 23 %: J = RMSE + 0.1 overshoot is about 2.3.
  EXPECT_NEAR(j0, 2.31, 0.05);
  EXPECT_LT(j1, 0.5 * j0) << "six evaluations should halve J";
  EXPECT_EQ(t["evaluations"], 7);  // the start, then max_evaluations
  const double a0 = t["start"]["alpha_per_N"], a1 = t["result"]["alpha_per_N"];
  EXPECT_DOUBLE_EQ(a0, 0.2);  // the tune file's start: paper-sim's alpha for 30 N, unscaled
  EXPECT_GT(a1, a0);          // a larger alpha keeps sigma small while the force rises
  // The validation set (the slope) was never seen by the optimiser and improves too here.
  const double v0 = t["validation"]["start"]["objective"],
               v1 = t["validation"]["result"]["objective"];
  EXPECT_LT(v1, 0.5 * v0);
  const json& ov = t["validation"]["result"]["runs"]["sim-slider-slope-dahi-exp"];
  EXPECT_EQ(ov["outcome"], "completed");
  EXPECT_LT(ov["/force_true/contact/overshoot_pct"].get<double>(), 10.0);

  // The preset file: the format scenarios name, the tuned value and the rest of paper-sim's
  // (as scaled to the training runs' f_d).
  const json p = json::parse(test::ReadFile(dir + "/slider-exp/preset.json"));
  EXPECT_EQ(p["name"], "slider-exp");
  EXPECT_EQ(p["controller"], "dahi");
  EXPECT_EQ(p["mode"], "exp");
  EXPECT_DOUBLE_EQ(p["values"]["alpha_per_N"].get<double>(), a1);
  // paper-sim's beta (0.03/N at 30 N) as the preset scales it to 20 N.
  EXPECT_DOUBLE_EQ(p["values"]["beta_s_per_N"].get<double>(), 0.045);
  EXPECT_DOUBLE_EQ(p["values"]["sigma_max"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(p["values"]["b_d_N_s_per_m"].get<double>(), 200.0);
  EXPECT_NE(p["derivation"].get<std::string>().find("LN_SBPLX"), std::string::npos);
  EXPECT_EQ(test::ReadFile(dir + "/copy.json"), test::ReadFile(dir + "/slider-exp/preset.json"));
  // The series of evaluation runs are not kept; their metrics are.
  size_t runs = 0;
  for (const auto& e : fs::directory_iterator(dir + "/slider-exp/runs")) {
    ++runs;
    EXPECT_TRUE(fs::exists(e.path() / "metrics.json")) << e.path();
    EXPECT_FALSE(fs::exists(e.path() / "timeseries.csv")) << e.path();
  }
  EXPECT_GE(runs, 6u);
}

TEST(Tune, SameEvaluationsWithOneOrTwoWorkersAndOnARerun) {
  const std::string dir = test::TempDir("tune-det");
  // Two starts side by side: every batch holds two candidates.
  const std::string f =
      Write(dir, "two", SliderProblem({{"name", "two"}, {"starts", 2}, {"max_evaluations", 4}}));
  const auto a = test::RunCli("tune '" + f + "' -j 1 -q --out '" + dir + "/j1'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = test::RunCli("tune '" + f + "' -j 2 -q --out '" + dir + "/j2'");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string csv = test::ReadFile(dir + "/j1/two/evaluations.csv");
  EXPECT_EQ(csv, test::ReadFile(dir + "/j2/two/evaluations.csv"));
  EXPECT_EQ(test::ReadFile(dir + "/j1/two/preset.json").size(),
            test::ReadFile(dir + "/j2/two/preset.json").size());
  // The start, then 4 evaluations of each start, two to a batch.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1 + 8);
  EXPECT_NE(csv.find("\n8,1,4,"), std::string::npos) << csv;
  // A rerun reuses every run and gives the same evaluations.
  const auto c = test::RunCli("tune '" + f + "' -j 2 -q --out '" + dir + "/j1'");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(csv, test::ReadFile(dir + "/j1/two/evaluations.csv"));
}

// The tape problem at the suite's 50 s (its first batch, two tape runs, takes seconds). SIGINT
// goes to the tune process alone (not its process group, whose workers the pool stops itself)
// once a run has started, its folder there. What is asserted holds whatever the timing: one
// line, nothing final, and no run folder that looks complete without being so.
TEST(Tune, SigintStopsWithOneLineAndNothingFinal) {
  const std::string dir = test::TempDir("tune-int");
  json j = json::parse(test::ReadFile(test::SourceDir() + "/scenarios/tune/tape-exp.json"));
  for (const char* set : {"training", "validation"})
    for (json& r : j[set])
      r["file"] = test::SourceDir() + "/scenarios/paper-exp/" +
                  fs::path(r["file"].get<std::string>()).filename().string();
  j["set"] = json::object();
  const std::string f = Write(dir, "tape", j);
  const std::string runs = dir + "/tape-exp/runs";
  test::BackgroundCli tune("tune '" + f + "' -j 2 -q --out '" + dir + "'");
  ASSERT_TRUE(tune.WaitFor([&] { return fs::exists(runs) && !fs::is_empty(runs); }))
      << "the tune ended before its first run started: " << tune.Wait().err;
  ASSERT_EQ(kill(tune.pid(), SIGINT), 0);
  const auto r = tune.Wait();
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("forcebench: tune tape-exp interrupted by SIGINT after ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(" evaluations: no tune.json and no preset written; run the same command "
                       "again (finished runs are reused)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/tape-exp/tune.json"));
  EXPECT_FALSE(fs::exists(dir + "/tape-exp/preset.json"));
  for (const auto& e : fs::directory_iterator(runs))
    if (!fs::exists(e.path() / "metrics.json")) {
      EXPECT_FALSE(fs::exists(e.path() / "timeseries.csv")) << e.path();
    }
  fs::remove_all(dir);
}

TEST(Tune, BadTuneFilesGetOneLineNamingFileAndKey) {
  const std::string dir = test::TempDir("tune-bad");
  struct Case {
    json patch;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{{"algorithmm", "LN_SBPLX"}}, ": /algorithmm: unknown key"},
      {{{"max_evaluations", "5"}}, ": /max_evaluations: expected a whole number"},
      {{{"starts", 0}}, ": /starts: expected a whole number in [1, 64], got 0"},
      {{{"algorithm", "LD_LBFGS"}}, ": /algorithm: \"LD_LBFGS\" is not one of"},
      {{{"mode", "fast"}}, ": /mode: \"fast\" is not one of: recip, exp"},
      {{{"parameters", {{{"name", "alpha_per_N"}, {"low", 1}, {"high", 2}, {"start", 3}}}}},
       ": /parameters/0/start: must lie within [low, high]"},
      {{{"parameters", {{{"name", "alpha_per_N"}, {"low", 0}, {"high", 2}}}}},
       ": /parameters/0/low: must be > 0 on a log scale"},
      {{{"parameters", {{{"name", "gain"}, {"low", 1}, {"high", 2}}}}},
       ": /parameters/0/name: \"gain\" is not one of"},
      {{{"parameters", {{{"name", "alpha_per_N"}, {"low", 0.5}, {"high", 2}}}}},
       ": /parameters/0: the start 0.3 (from run sim-slider-plane-dahi-exp) lies outside"},
      {{{"objective", {{"terms", json::array()}}}}, ": /objective: needs at least one term"},
      {{{"objective", {{"limits", {{{"metric", "/x"}, {"max", 1}, {"min", 0}}}}}}},
       ": /objective/limits/0: needs exactly one of max, min"},
      {{{"initial_step", 2}}, ": /initial_step: must lie in (0, 1]"},
      {{{"training",
         {{{"file", test::SourceDir() + "/scenarios/paper-sim/plane.json"}, {"only", {"*-hi"}}}}}},
       ": /training/0: run sim-slider-plane-hi is controller hi, expected dahi exp"},
      {{{"training",
         {{{"file", test::SourceDir() + "/scenarios/paper-sim/plane.json"},
           {"only", {"nothing"}}}}}},
       ": /training/0/only: no run of"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string f = Write(dir, "bad" + std::to_string(i), SliderProblem(cases[i].patch));
    const auto r = test::RunCli("tune '" + f + "' --out '" + dir + "/out'");
    EXPECT_EQ(r.exit_code, 2) << cases[i].patch.dump() << "\n" << r.err;
    EXPECT_NE(r.err.find(f + cases[i].expect), std::string::npos) << cases[i].patch.dump() << "\n"
                                                                  << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir + "/out")) << "nothing may be written for a bad tune file";
}

}  // namespace
}  // namespace fb
