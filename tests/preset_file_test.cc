// Preset files (scenario/preset_file.h): the shipped files give exactly the values their
// derivations state, scaled presets follow the task, user presets are found by path and by name,
// and scenario discovery never takes a preset file for a scenario. Bad preset files are in
// bad_input_test.cc.
#include "scenario/preset_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "control/dahi.h"
#include "runner/schema.h"
#include "support/suite.h"
#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;

const DahiParams& Dahi(const Scenario& s) { return s.controller.As<DahiParams>(); }

std::vector<Scenario> LoadText(const std::string& text, const std::string& source,
                               const std::vector<std::string>& sets = {}) {
  std::vector<Override> o;
  for (const std::string& s : sets) o.push_back(ParseOverride(s));
  return LoadScenarioJson(nlohmann::json::parse(text), source, o);
}

const char* const kDahiExp = R"({"schema_version": 1, "name": "d",
  "control": {"controller": {"type": "dahi", "preset": "PRESET", "mode": "exp"}},
  "task": {"duration_s": 0.2, "tracking_start_s": 0.1, "force_N": 30}})";

std::string With(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

// The suites' values, bit for bit: the numbers the derivations give.
TEST(PresetFiles, ShippedValuesAtThePapersPoints) {
  const auto sim = test::Load("scenarios/paper-sim/plane.json", {}, {"*-dahi-*"});
  ASSERT_EQ(sim.size(), 2u);
  const DahiParams& recip = Dahi(sim[0]);
  const DahiParams& exp = Dahi(sim[1]);
  EXPECT_EQ(recip.alpha_per_N, 20.0);
  EXPECT_EQ(recip.beta_s_per_N, 0.03);
  EXPECT_EQ(recip.U, 20.0);
  EXPECT_EQ(recip.sigma_max, 0.05);
  EXPECT_EQ(exp.alpha_per_N, 0.2);
  EXPECT_EQ(exp.beta_s_per_N, 0.03);
  EXPECT_EQ(exp.U, (1.0 + 200.0 * 0.004) / (200.0 * 0.004));
  const auto tape = test::Load("scenarios/paper-exp/clamped.json", {}, {"*-dahi-*"});
  ASSERT_EQ(tape.size(), 2u);
  EXPECT_EQ(Dahi(tape[0]).alpha_per_N, 1430.0);
  EXPECT_EQ(Dahi(tape[0]).beta_s_per_N, 0.3);
  EXPECT_EQ(Dahi(tape[0]).U, 1.0 / 0.007);
  EXPECT_EQ(Dahi(tape[1]).alpha_per_N, 2.65);
  EXPECT_EQ(Dahi(tape[1]).U, (1.0 + 450.0 * 0.004) / (450.0 * 0.004));
  EXPECT_EQ(Dahi(tape[1]).sigma_max, 0.007);
  // Factor 1 at the reference point, reported beside the value.
  ASSERT_EQ(sim[1].controller.scaled.size(), 3u);
  for (const ScaledPresetValue& v : sim[1].controller.scaled) EXPECT_EQ(v.factor, 1.0) << v.name;
  EXPECT_EQ(sim[1].controller.preset, "paper-sim");
  EXPECT_EQ(fs::path(sim[1].controller.preset_source).filename(), "paper-sim-dahi-exp.preset.json");
}

// α·f_d and β·f_d held, U from eq. 43 for the scenario's b_d; a value the scenario sets wins.
TEST(PresetFiles, ScaledPresetFollowsTheTask) {
  const std::string text = With(kDahiExp, "PRESET", "paper-sim");
  const Scenario s =
      LoadText(text, "mem.json", {"/task/force_N=20", "/control/controller/b_d_N_s_per_m=400"})
          .at(0);
  EXPECT_NEAR(Dahi(s).alpha_per_N * 20.0, 6.0, 1e-12);
  EXPECT_NEAR(Dahi(s).beta_s_per_N * 20.0, 0.9, 1e-12);
  EXPECT_NEAR(Dahi(s).U, (1.0 + 400 * 0.004) / (400 * 0.004), 1e-12);
  EXPECT_EQ(Dahi(s).sigma_max, 0.05);
  // The resolved echo holds the values used, and loading it again gives them back.
  const auto& echo = s.resolved["control"]["controller"];
  EXPECT_NEAR(echo["alpha_per_N"].get<double>(), 0.3, 1e-15);
  const Scenario again = LoadScenarioJson(nlohmann::json::parse(s.resolved.dump()), "again").at(0);
  EXPECT_EQ(Dahi(again).alpha_per_N, Dahi(s).alpha_per_N);
  EXPECT_EQ(Dahi(again).U, Dahi(s).U);
  EXPECT_TRUE(again.controller.scaled.empty());  // every value is the scenario's own now

  const Scenario own =
      LoadText(text, "mem.json", {"/task/force_N=20", "/control/controller/alpha_per_N=0.25"})
          .at(0);
  EXPECT_EQ(Dahi(own).alpha_per_N, 0.25);
  EXPECT_NEAR(Dahi(own).beta_s_per_N, 0.045, 1e-15);
  ASSERT_EQ(own.controller.scaled.size(), 2u);
  EXPECT_EQ(own.controller.scaled[0].name, "beta_s_per_N");
  EXPECT_EQ(own.controller.scaled[0].rule, "1/f_d");
  EXPECT_NEAR(own.controller.scaled[0].factor, 1.5, 1e-15);
}

// metrics.json's controller block shows what the scaled preset resolved to.
TEST(PresetFiles, MetricsShowTheScaledValues) {
  const std::string text = With(kDahiExp, "PRESET", "paper-sim");
  const auto runs = test::RunAll(LoadText(text, "mem.json", {"/task/force_N=20"}));
  const auto& ctl = runs.at("d").metrics["controller"];
  EXPECT_EQ(ctl["preset"], "paper-sim");
  EXPECT_NEAR(ctl["preset_scaled"]["alpha_per_N"]["value"].get<double>(), 0.3, 1e-15);
  EXPECT_NEAR(ctl["preset_scaled"]["alpha_per_N"]["factor"].get<double>(), 1.5, 1e-15);
  EXPECT_EQ(ctl["preset_scaled"]["U"]["rule"], "eq43");
}

const char* const kMine =
    R"({"name": "mine", "controller": "dahi", "mode": "exp", "derivation": "by hand",
        "values": {"alpha_per_N": 0.4, "sigma_max": 0.04}})";

// By path, relative to the scenario file; the echo names the file absolutely so that a resolved
// scenario loads from anywhere.
TEST(PresetFiles, ByPathRelativeToTheScenario) {
  const std::string dir = test::TempDir("preset-path");
  fs::create_directories(dir + "/sub/p");
  test::WriteFile(dir + "/sub/p/mine.json", kMine);
  test::WriteFile(dir + "/sub/s.json", With(kDahiExp, "PRESET", "p/mine.json"));
  const Scenario s = LoadScenarioFile(dir + "/sub/s.json").at(0);
  EXPECT_EQ(Dahi(s).alpha_per_N, 0.4);
  EXPECT_EQ(Dahi(s).sigma_max, 0.04);
  EXPECT_EQ(Dahi(s).beta_s_per_N, DahiParams{}.beta_s_per_N);  // not in the file: the default
  EXPECT_EQ(s.controller.preset, dir + "/sub/p/mine.json");
  EXPECT_TRUE(s.controller.scaled.empty());
  const Scenario again = LoadScenarioJson(nlohmann::json::parse(s.resolved.dump()), "x").at(0);
  EXPECT_EQ(Dahi(again).alpha_per_N, 0.4);
  fs::remove_all(dir);
}

// By name in a folder of FORCEBENCH_PRESET_PATH, which comes before the shipped folder (a user
// preset of a shipped name shadows it); the listing says where each comes from.
TEST(PresetFiles, ByNameOnTheSearchPath) {
  const std::string dir = test::TempDir("preset-dir");
  test::WriteFile(dir + "/mine.json", kMine);
  test::WriteFile(dir + "/sim.json", With(kMine, "\"mine\"", "\"paper-sim\""));
  const std::size_t n_shipped = ListPresets(DefaultSchema().controllers).presets.size();
  setenv("FORCEBENCH_PRESET_PATH", dir.c_str(), 1);
  const Scenario mine = LoadText(With(kDahiExp, "PRESET", "mine"), "m").at(0);
  EXPECT_EQ(Dahi(mine).alpha_per_N, 0.4);
  EXPECT_EQ(mine.controller.preset_source, dir + "/mine.json");
  const Scenario shadow = LoadText(With(kDahiExp, "PRESET", "paper-sim"), "m").at(0);
  EXPECT_EQ(Dahi(shadow).alpha_per_N, 0.4);
  const PresetListing l = ListPresets(DefaultSchema().controllers);
  ASSERT_EQ(l.presets.size(), n_shipped + 2);
  EXPECT_EQ(l.presets[0].source, dir + "/mine.json");
  int shadowed = 0;
  for (std::size_t i = 0; i < l.presets.size(); ++i)
    if (l.shadowed[i]) {
      ++shadowed;
      EXPECT_EQ(l.presets[i].name, "paper-sim");
      EXPECT_EQ(l.presets[i].mode, "exp");
      EXPECT_EQ(l.presets[i].controller, "dahi");
    }
  EXPECT_EQ(shadowed, 1);
  unsetenv("FORCEBENCH_PRESET_PATH");
  const Scenario shipped = LoadText(With(kDahiExp, "PRESET", "paper-sim"), "m").at(0);
  EXPECT_EQ(Dahi(shipped).alpha_per_N, 0.2);
  fs::remove_all(dir);
}

// The CLI: --presets, where `list` says each preset comes from, and folders of scenarios with
// preset files beside them (a presets/ folder, *.preset.json) run only the scenarios.
TEST(PresetFiles, CommandLine) {
  const std::string dir = test::TempDir("preset-cli");
  fs::create_directories(dir + "/suite/presets");
  test::WriteFile(dir + "/suite/presets/mine.json", kMine);
  test::WriteFile(dir + "/suite/other.preset.json", With(kMine, "\"mine\"", "\"other\""));
  test::WriteFile(dir + "/suite/s.json", With(kDahiExp, "PRESET", "mine"));
  const std::string presets = "--presets " + test::ShellQuote(dir + "/suite/presets");
  const test::CliResult v = test::RunCli("validate " + test::ShellQuote(dir + "/suite") + " " +
                                         presets + " --set /task/force_N=20");
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(v.out,
            "ok d (" + dir + "/suite/s.json); preset mine (" + dir + "/suite/presets/mine.json)\n");
  const test::CliResult sim = test::RunCli(
      "validate scenarios/paper-sim/plane.json --only '*-dahi-exp' --set "
      "/task/force_N=20");
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_NE(sim.out.find("alpha_per_N=0.3 (x1.5 by 1/f_d) beta_s_per_N=0.045 (x1.5 by 1/f_d) "
                         "U=2.25 (x1 by eq43)"),
            std::string::npos)
      << sim.out;
  const test::CliResult list =
      test::RunCli("list --scenarios " + test::ShellQuote(dir + "/suite") + " " + presets);
  EXPECT_EQ(list.exit_code, 0) << list.err;
  // The scenarios' group (the presets have their own, below it).
  const std::string scenarios = list.out.substr(0, list.out.find("\n\n"));
  EXPECT_NE(scenarios.find("s.json"), std::string::npos) << scenarios;
  EXPECT_EQ(scenarios.find("mine.json"), std::string::npos) << scenarios;
  EXPECT_EQ(scenarios.find("other.preset.json"), std::string::npos) << scenarios;
  EXPECT_NE(list.out.find("  mine for dahi mode exp: alpha_per_N=0.4 sigma_max=0.04\n      from " +
                          dir + "/suite/presets/mine.json\n"),
            std::string::npos)
      << list.out;
  EXPECT_NE(list.out.find("scenarios/presets/paper-sim-dahi-exp.preset.json\n      scaled from "
                          "f_d = 30 N, T = 0.004 s: alpha_per_N by 1/f_d beta_s_per_N by 1/f_d "
                          "U by eq43\n"),
            std::string::npos)
      << list.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fb
