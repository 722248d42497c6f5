// Sweep files and their expansion: grid, zip and random combinations, linear and
// log ranges, samples reproducible by seed, content-derived task ids, and every sweep-file
// error as one line naming the axis, the point and the range (exit 2). No simulation here.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/errors.h"
#include "support/test_support.h"
#include "sweep/expand.h"
#include "sweep/summary.h"
#include "sweep/sweep_file.h"

namespace fb {
namespace {

using json = nlohmann::json;

// A sweep over the paper-sim plane's AHI 0.05 run with the given axes and extra keys.
json Sweep(const std::vector<json>& axes, const json& extra = json::object()) {
  json j = {{"schema_version", 1},
            {"name", "t"},
            {"base",
             {{{"file", test::SourceDir() + "/scenarios/paper-sim/plane.json"},
               {"only", {"*-ahi-0.05"}}}}},
            {"axes", axes}};
  j.update(extra);
  return j;
}

std::vector<SweepTask> Expand(const json& j, int max_tasks = kDefaultMaxTasks) {
  return ExpandSweep(LoadSweepJson(j, "t.json"), max_tasks);
}

const json kSigma = {{"pointer", "/control/controller/sigma"}, {"values", {0.01, 0.02, 0.03}}};
const json kBd = {
    {"name", "b_d"}, {"pointer", "/control/controller/b_d_N_s_per_m"}, {"values", {100, 200}}};

TEST(SweepExpand, GridIsTheCartesianProductLastAxisFastest) {
  const auto t = Expand(Sweep({kSigma, kBd}));
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].name, "sim-slider-plane-ahi-0.05_sigma0.01_b_d100");
  EXPECT_EQ(t[1].name, "sim-slider-plane-ahi-0.05_sigma0.01_b_d200");
  EXPECT_EQ(t[5].name, "sim-slider-plane-ahi-0.05_sigma0.03_b_d200");
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].index, static_cast<int>(i));
    EXPECT_EQ(t[i].scenario["name"], t[i].name);
    EXPECT_DOUBLE_EQ(t[i].scenario["control"]["controller"]["sigma"].get<double>(),
                     t[i].axes["sigma"].get<double>());
    EXPECT_DOUBLE_EQ(t[i].scenario["control"]["controller"]["b_d_N_s_per_m"].get<double>(),
                     t[i].axes["b_d"].get<double>());
  }
}

TEST(SweepExpand, ZipPairsTheIthPoints) {
  json bd = kBd;
  bd["values"] = {100, 200, 300};
  const auto t = Expand(Sweep({kSigma, bd}, {{"combine", "zip"}}));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t[2].axes["sigma"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(t[2].axes["b_d"].get<double>(), 300.0);
}

TEST(SweepExpand, LinearAndLogRanges) {
  const Axis lin = LoadSweepJson(Sweep({{{"pointer", "/task/force_N"},
                                         {"range", {{"from", 10}, {"to", 50}, {"steps", 5}}}}}),
                                 "t.json")
                       .axes[0];
  const auto p = AxisPoints(lin);
  ASSERT_EQ(p.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(p[i].get<double>(), 10.0 + 10.0 * i, 1e-12);
  const Axis lg =
      LoadSweepJson(
          Sweep({{{"pointer", "/control/controller/sigma"},
                  {"range", {{"from", 0.001}, {"to", 0.1}, {"steps", 5}, {"scale", "log"}}}}}),
          "t.json")
          .axes[0];
  const auto q = AxisPoints(lg);
  ASSERT_EQ(q.size(), 5u);
  EXPECT_DOUBLE_EQ(q[0].get<double>(), 0.001);
  EXPECT_DOUBLE_EQ(q[4].get<double>(), 0.1);  // the end exactly
  for (int i = 1; i < 5; ++i)                 // geometric: ratio 10^0.5
    EXPECT_NEAR(q[i].get<double>() / q[i - 1].get<double>(), std::sqrt(10.0), 1e-12);
}

TEST(SweepExpand, RandomSamplesAreReproducibleBySeedAndInBounds) {
  auto sweep = [](int seed) {
    return Sweep(
        {{{"pointer", "/workpiece/stiffness_N_per_m"},
          {"sample", {{"dist", "uniform"}, {"low", 2000}, {"high", 8000}, {"seed", seed}}}},
         {{"pointer", "/sensor/delay_ticks"},
          {"sample", {{"dist", "choice"}, {"values", {0, 1, 2, 3}}, {"seed", 5}}}},
         {{"pointer", "/sensor/noise_std_N"},
          {"sample", {{"dist", "log_uniform"}, {"low", 0.001}, {"high", 0.2}}}},
         {{"pointer", "/task/force_N"},
          {"sample", {{"dist", "normal"}, {"mean", 30}, {"std", 10}, {"clip", {20, 40}}}}}},
        {{"combine", "random"}, {"samples", 50}});
  };
  const auto a = Expand(sweep(7)), b = Expand(sweep(7)), c = Expand(sweep(8));
  ASSERT_EQ(a.size(), 50u);
  std::set<int> delays;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].axes, b[i].axes);
    const double k = a[i].axes["stiffness_N_per_m"].get<double>();
    EXPECT_GT(k, 2000.0);
    EXPECT_LT(k, 8000.0);
    EXPECT_NE(k, c[i].axes["stiffness_N_per_m"].get<double>());     // another seed, other draws
    EXPECT_EQ(a[i].axes["delay_ticks"], c[i].axes["delay_ticks"]);  // its own seed: unchanged
    delays.insert(a[i].axes["delay_ticks"].get<int>());
    const double n = a[i].axes["noise_std_N"].get<double>();
    EXPECT_GE(n, 0.001);
    EXPECT_LE(n, 0.2);
    const double f = a[i].axes["force_N"].get<double>();
    EXPECT_GE(f, 20.0);
    EXPECT_LE(f, 40.0);
  }
  EXPECT_EQ(delays.size(), 4u);  // 50 draws from 4 choices hit every one
  EXPECT_EQ(a[3].name, "sim-slider-plane-ahi-0.05_s0003");
}

TEST(SweepExpand, ReplicatesGetIndependentSeeds) {
  const auto t = Expand(Sweep({kBd}, {{"replicates", 3}}));
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].name, "sim-slider-plane-ahi-0.05_b_d100_r0");
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(t[r].replicate, r);
    EXPECT_EQ(t[r].scenario["seed"].get<int>(), 1 + r);  // the base seed is 1
  }
}

TEST(SweepExpand, IdsDependOnContentNotPosition) {
  json reversed = kSigma;
  reversed["values"] = {0.03, 0.02, 0.01};
  const auto a = Expand(Sweep({kSigma})), b = Expand(Sweep({reversed}));
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].id, b[2].id);  // the same point at another position: the same id
  EXPECT_EQ(a[2].id, b[0].id);
  EXPECT_NE(a[0].id, a[1].id);
  EXPECT_EQ(a[0].id.size(), 16u);
  EXPECT_EQ(a[0].id, TaskIdOf(a[0].scenario));
  // A fixed override changes the content, hence every id.
  const auto c = Expand(Sweep({kSigma}, {{"set", {{"/task/force_N", 20}}}}));
  EXPECT_NE(a[0].id, c[0].id);
  EXPECT_DOUBLE_EQ(c[0].scenario["task"]["force_N"].get<double>(), 20.0);
}

TEST(SweepExpand, InlineBaseScenario) {
  json j = Sweep({kBd});
  j["base"] = {{{"scenario",
                 {{"schema_version", 1},
                  {"name", "inline"},
                  {"plant", {{"type", "slider"}}},
                  {"workpiece", {{"type", "spring_plate"}}},
                  {"control", {{"controller", {{"type", "hi"}}}}}}}}};
  const auto t = Expand(j);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1].name, "inline_b_d200");
  EXPECT_EQ(t[1].base, "inline");
  EXPECT_DOUBLE_EQ(t[1].scenario["control"]["controller"]["b_d_N_s_per_m"].get<double>(), 200.0);
  EXPECT_DOUBLE_EQ(t[1].scenario["task"]["force_N"].get<double>(), 30.0);  // a default, filled
}

TEST(SweepExpand, IntegerAxesRound) {
  const auto t = Expand(Sweep({{{"pointer", "/sensor/delay_ticks"},
                                {"integer", true},
                                {"range", {{"from", 0}, {"to", 3}, {"steps", 4}}}}}));
  ASSERT_EQ(t.size(), 4u);
  EXPECT_TRUE(t[2].axes["delay_ticks"].is_number_integer());
  EXPECT_EQ(t[2].scenario["sensor"]["delay_ticks"].get<int>(), 2);
}

// Each bad sweep file: exit 2 and one line on stderr holding every given fragment.
void ExpectRefused(const json& sweep, const std::vector<std::string>& fragments,
                   const std::string& extra_args = "") {
  const std::string dir = test::TempDir("sweep-bad");
  test::WriteFile(dir + "/bad.json", sweep.dump(2));
  const auto r = test::RunCli("sweep '" + dir + "/bad.json' --out '" + dir + "/out' " + extra_args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const std::string& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out")) << "bad input wrote results";
}

TEST(SweepErrors, AxisNamingNoScenarioKey) {
  ExpectRefused(Sweep({{{"pointer", "/control/controller/sgma"}, {"values", {0.01}}}}),
                {"axis sgma (/control/controller/sgma) point 0.01", "unknown key"});
}

TEST(SweepErrors, PointOutsideTheKeysRange) {
  ExpectRefused(
      Sweep({{{"pointer", "/sensor/noise_std_N"}, {"values", {0.1, -0.5}}}}),
      {"axis noise_std_N (/sensor/noise_std_N) point -0.5", "/sensor/noise_std_N", "[0, inf)"});
}

TEST(SweepErrors, PointBeyondTheStabilityBound) {
  ExpectRefused(
      Sweep(
          {kSigma, {{"pointer", "/control/controller/sigma"}, {"name", "s2"}, {"values", {0.9}}}}),
      {"axis s2 (/control/controller/sigma) point 0.9", "0 < σ < 0.444"});
}

TEST(SweepErrors, EmptySweepAndTaskLimit) {
  json none = Sweep({kSigma});
  none["base"][0]["only"] = {"no-such-run"};
  ExpectRefused(none, {"/base/0/only", "no run of the base matches"});
  ExpectRefused(Sweep({kSigma, kBd}),
                {"expands to 6 tasks, more than the limit of 5", "--max-tasks"}, "--max-tasks 5");
}

TEST(SweepErrors, MalformedSweepFiles) {
  json j = Sweep({kSigma});
  j["colour"] = 1;
  ExpectRefused(j, {"/colour: unknown key"});
  ExpectRefused(Sweep({{{"pointer", "/control/controller/sigma"},
                        {"range", {{"from", 0}, {"to", 1}, {"steps", 3}, {"scale", "log"}}}}}),
                {"/axes/0/range", "from > 0"});
  ExpectRefused(Sweep({kSigma, kBd}, {{"combine", "zip"}}),
                {"zip needs axes of equal length", "axis b_d has 2 points"});
  ExpectRefused(Sweep({kSigma}, {{"combine", "random"}}), {"/samples", "required"});
  // A count beyond an int is refused, not wrapped (4294967297 would have become 1).
  ExpectRefused(Sweep({kSigma}, {{"replicates", 4294967297LL}}),
                {"/replicates: expected a whole number in [1, 2147483647], got 4294967297"});
  ExpectRefused(Sweep({{{"pointer", "sigma"}, {"values", {1}}}}),
                {"/axes/0/pointer", "not a JSON pointer"});
  ExpectRefused(Sweep({kSigma}, {{"objectives", {{{"metric", "rmse"}}}}}),
                {"/objectives/0/metric", "not a name in /metrics"});
}

TEST(SweepDryRun, PrintsEveryTaskAndWritesNothing) {
  const std::string dir = test::TempDir("sweep-dry");
  test::WriteFile(dir + "/s.json", Sweep({kSigma, kBd}).dump());
  const auto r = test::RunCli("sweep '" + dir + "/s.json' --dry-run --out '" + dir + "/out'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sim-slider-plane-ahi-0.05_sigma0.02_b_d200"), std::string::npos);
  EXPECT_NE(r.out.find("6 tasks, every one validated"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(SweepStability, BuiltInRuleAndVerdictPointer) {
  const json m = {
      {"outcome", {{"status", "completed"}}},
      {"force_true", {{"tracking", {{"max_abs_err_N", 2.5}}}, {"contact_losses", {{"count", 1}}}}},
      {"stability", {{"verdict", "oscillating"}}}};
  StabilityRule r;  // max |error| <= 5 N, contact losses not checked
  EXPECT_TRUE(IsStable(r, m));
  r.max_abs_err_N = 2.0;
  EXPECT_FALSE(IsStable(r, m));
  r.max_abs_err_N = 3.0;
  r.max_contact_losses = 0;
  EXPECT_FALSE(IsStable(r, m));
  json diverged = m;
  diverged["outcome"]["status"] = "diverged";
  EXPECT_FALSE(IsStable(StabilityRule{}, diverged));
  // The same sweep switched to the metrics' own verdict by naming its pointer.
  const SweepSpec spec = LoadSweepJson(
      Sweep({kSigma},
            {{"stability",
              {{"pointer", "/stability/verdict"}, {"stable_values", {"settled", "oscillating"}}}}}),
      "t.json");
  EXPECT_TRUE(IsStable(spec.stability, m));
  json settled_only = m;
  settled_only["stability"]["verdict"] = "unstable";
  EXPECT_FALSE(IsStable(spec.stability, settled_only));
  EXPECT_FALSE(IsStable(spec.stability, json::object()));  // no verdict: not stable
}

TEST(SweepSlurmScripts, NoSubmitWritesTheArrayAndCollectScripts) {
  const std::string dir = test::TempDir("sweep-nosubmit");
  test::WriteFile(dir + "/s.json", Sweep({kSigma, kBd}).dump());
  const auto r = test::RunCli("sweep '" + dir +
                              "/s.json' --backend slurm --no-submit "
                              "--slurm-limit 3 --slurm-time 00:10:00 --slurm-mem 2G --out '" +
                              dir + "/out'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = test::ReadFile(dir + "/out/t/slurm/array.sh");
  for (const char* line :
       {"#SBATCH --array=0-5%3", "#SBATCH --time=00:10:00", "#SBATCH --mem=2G",
        "/out/t/slurm/logs/task-%a.out", "--run-task \"$SLURM_ARRAY_TASK_ID\"", "--record-crash"})
    EXPECT_NE(a.find(line), std::string::npos) << line << "\n" << a;
  const std::string c = test::ReadFile(dir + "/out/t/slurm/collect.sh");
  EXPECT_NE(c.find("--collect"), std::string::npos) << c;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/t/summary.csv"));  // nothing ran
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

TEST(SweepDocs, ReferenceMatchesTheCode) {
  const auto r = test::RunCli("sweep --reference");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, test::ReadFile(test::SourceDir() + "/docs/reference/sweep.md"))
      << "docs/reference/sweep.md is stale: regenerate with\n"
         "  bash scripts/make_docs_reference.sh";
}

TEST(SweepDocs, StudyFilesExpand) {
  for (const char* f : {"sigma-map", "dahi-map", "monte-carlo"}) {
    const auto t = ExpandSweep(
        LoadSweepFile(test::SourceDir() + "/scenarios/sweeps/" + std::string(f) + ".json"));
    EXPECT_GE(t.size(), 200u) << f;
  }
}

}  // namespace
}  // namespace fb
