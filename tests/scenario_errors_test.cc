// Bad input, end to end through the CLI: each malformed scenario exits 2 with one clear
// message naming the file, the JSON path and the allowed range.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "support/test_support.h"

namespace fb {
namespace {

const char* const kValid = R"({
  "schema_version": 1,
  "name": "valid",
  "control": {"controller": {"type": "ahi", "preset": "paper-sim"}},
  "task": {"duration_s": 0.2, "tracking_start_s": 0.1}
})";

struct BadCase {
  std::string name;
  std::string json;        // the scenario text
  std::string extra_args;  // more CLI arguments
  std::string expect;      // a substring of stderr
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

std::vector<BadCase> Cases() {
  const std::string v = kValid;
  return {
      {"syntax", Replace(v, "\"valid\",", "\"valid\""), "",
       "syntax.json:4:11: invalid JSON: syntax error while parsing object"},
      {"duplicate_key", Replace(v, "\"name\": \"valid\",", "\"name\": \"a\", \"name\": \"b\","), "",
       "/name: duplicate key \"name\""},
      {"unknown_top_key", Replace(v, "\"name\"", "\"colour\": 1, \"name\""), "",
       "/colour: unknown key; allowed keys here: schema_version, name"},
      {"unknown_nested_key", Replace(v, "\"duration_s\"", "\"durration_s\""), "",
       "/task/durration_s: unknown key (did you mean duration_s?); allowed keys here: force_N"},
      {"wrong_type", Replace(v, "\"duration_s\": 0.2", "\"duration_s\": \"0.2\""), "",
       "/task/duration_s: expected a number, got the string \"0.2\""},
      {"out_of_range", Replace(v, "\"duration_s\": 0.2", "\"duration_s\": 0.2, \"force_N\": -3"),
       "", "/task/force_N: -3 is out of range; allowed [0.001, 10000]"},
      {"not_whole", Replace(v, "\"task\"", "\"sensor\": {\"delay_ticks\": 1.5}, \"task\""), "",
       "/sensor/delay_ticks: expected a whole number, got 1.5"},
      {"unknown_controller", Replace(v, "\"ahi\"", "\"pid\""), "",
       "/control/controller/type: unknown controller \"pid\" (did you mean pi?); registered: hi, "
       "ahi, dahi, pi (a plugin's controllers are registered with --plugin FILE or "
       "FORCEBENCH_PLUGINS)"},
      {"unknown_preset", Replace(v, "paper-sim", "paper-2020"), "",
       "/control/controller/preset: no preset \"paper-2020\" for controller \"ahi\""},
      {"stability_bound", Replace(v, "\"preset\": \"paper-sim\"", "\"sigma\": 0.9"), "",
       "/control/controller/sigma: 0.9 breaks the stability bound 0 < σ < 0.444 (b_d=200"},
      {"euler_limit", Replace(v, "\"preset\": \"paper-sim\"", "\"b_d_N_s_per_m\": 600"), "",
       "/control/controller/b_d_N_s_per_m: b_d*T/m_d = 2.4 breaks the explicit-Euler limit"},
      {"substeps", Replace(v, "\"task\"", "\"physics\": {\"timestep_s\": 0.0007}, \"task\""), "",
       "/physics/timestep_s: 0.0007 does not divide the control period 0.004"},
      {"delay_not_whole",
       Replace(v, "\"control\": {", "\"control\": {\"command_delay_s\": 0.0007, "), "",
       "/control/command_delay_s: 0.0007 is not a whole number of timesteps (0.0005 s) below the "
       "control period 0.004"},
      {"delay_a_period", Replace(v, "\"control\": {", "\"control\": {\"command_delay_s\": 0.004, "),
       "",
       "/control/command_delay_s: 0.004 is not a whole number of timesteps (0.0005 s) below the "
       "control period 0.004"},
      {"tracking_after_end", Replace(v, "\"tracking_start_s\": 0.1", "\"tracking_start_s\": 3"), "",
       "/task/tracking_start_s: 3 is after the end of the run (duration_s = 0.2)"},
      {"schema_version", Replace(v, "\"schema_version\": 1", "\"schema_version\": 7"), "",
       "/schema_version: got 7; this forcebench reads schema_version 1"},
      {"missing_name", Replace(v, "\"name\": \"valid\",", ""), "",
       "/name: missing; every scenario has a name"},
      {"bad_name", Replace(v, "\"valid\"", "\"../escape\""), "", "/name: \"../escape\" is not a"},
      {"bad_choice",
       Replace(v, "\"task\"", "\"physics\": {\"integrator\": \"leapfrog\"}, \"task\""), "",
       "/physics/integrator: \"leapfrog\" is not allowed; expected one of: Euler, RK4"},
      {"duplicate_variant",
       Replace(v, "\"task\"", "\"variants\": [{\"name\": \"a\"}, {\"name\": \"a\"}], \"task\""), "",
       "/variants/1/name: duplicate variant \"a\""},
      {"plate_stiffness",
       Replace(v, "\"task\"", "\"workpiece\": {\"stiffness_amplitude_N_per_m\": 5000}, \"task\""),
       "", "/workpiece/stiffness_amplitude_N_per_m: 5000 must be below stiffness_N_per_m"},
      {"contact_timeconst",
       Replace(v, "\"task\"", "\"workpiece\": {\"contact_timeconst_s\": 0.0006}, \"task\""), "",
       "/workpiece/contact_timeconst_s: 0.0006 is below 2 * timestep_s = 0.001"},
      {"set_out_of_range", v, "--set /control/controller/sigma=2",
       "/control/controller/sigma: 2 is out of range; allowed [0, 1] (the value comes from --set"},
      {"set_unknown_key", v, "--set /task/speed=3", "/task/speed: unknown key; allowed keys here"},
      {"set_unknown_section", v, "--set /nothing/here=3",
       "/nothing: unknown key; allowed keys here: schema_version"},
      {"set_not_an_object", v, "--set /task/duration_s/x=3",
       "--set /task/duration_s/x: /task/duration_s is not an object"},
      {"set_camera", v, "--set /outputs/frames_camera=top",
       "/outputs/frames_camera: the model slider.xml has no camera named \"top\"; its cameras: "
       "side, contact"},
      {"set_syntax", v, "--set task/force_N=3",
       "--set task/force_N=3: expected /json/pointer=VALUE"},
  };
}

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, ExitsTwoWithAClearMessage) {
  const BadCase& c = GetParam();
  const std::string dir = test::TempDir("bad");
  const std::string path = dir + "/" + c.name + ".json";
  test::WriteFile(path, c.json);
  for (const std::string verb : {"validate", "run"}) {
    const std::string out = dir + "/out";
    const auto r = test::RunCli(verb + " '" + path + "' " + c.extra_args +
                                (verb == "run" ? " --out '" + out + "'" : ""));
    EXPECT_EQ(r.exit_code, 2) << verb << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos)
        << verb << "\nexpected: " << c.expect << "\ngot:      " << r.err;
    // Command-line syntax errors name the argument; everything else names the file too.
    if (c.name != "set_syntax") {
      EXPECT_NE(r.err.find(path), std::string::npos) << "the message names the file: " << r.err;
    }
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    if (verb == "run") {
      EXPECT_FALSE(std::filesystem::exists(out)) << "bad input must write nothing";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Malformed, BadScenario, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

TEST(BadInput, MissingScenarioFile) {
  const auto r = test::RunCli("validate /nonexistent/x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/x.json: cannot open the file"), std::string::npos) << r.err;
}

TEST(BadInput, UnwritableOutputFolder) {
  const std::string dir = test::TempDir("unwritable");
  const std::string path = dir + "/ok.json";
  test::WriteFile(path, kValid);
  test::WriteFile(dir + "/a-file", "x");
  // A regular file where a folder is needed: even root cannot create a folder inside it.
  const auto r = test::RunCli("run '" + path + "' --out '" + dir + "/a-file/results'");
  EXPECT_EQ(r.exit_code, 2);
  // Found before the run, naming the folder, the run and the component in the way.
  EXPECT_NE(r.err.find(dir +
                       "/a-file/results/valid: the output folder of run valid cannot be "
                       "created: " +
                       dir + "/a-file is a file, not a folder"),
            std::string::npos)
      << r.err;
}

TEST(BadInput, MissingModelFile) {
  const std::string dir = test::TempDir("model");
  const std::string path = dir + "/ok.json";
  test::WriteFile(path, kValid);
  const auto r = test::RunCli("run '" + path + "' --out '" + dir + "/out'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string cmd = "FORCEBENCH_MODELS=/nonexistent '" + test::CliPath() + "' run '" + path +
                          "' --out '" + dir + "/out2' 2>'" + dir + "/err'";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(test::ReadFile(dir + "/err").find("/nonexistent/slider.xml: model file not found"),
            std::string::npos);
}

// What only the model can tell is checked before anything runs: an arm path out of reach.
TEST(BadInput, UnreachableArmPathIsCaughtByValidate) {
  for (const std::string verb : {"validate", "run"}) {
    const std::string out = test::TempDir("reach");
    const auto r =
        test::RunCli(verb + " scenarios/arm-sim/plane.json --set /task/path_speed_m_per_s=1" +
                     (verb == "run" ? " --out '" + out + "/r'" : ""));
    EXPECT_EQ(r.exit_code, 2) << verb << ": " << r.err;
    EXPECT_NE(r.err.find("scenarios/arm-sim/plane.json: /task/path_speed_m_per_s: the path"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(out + "/r")) << "nothing is written";
  }
}

TEST(BadInput, UnknownVerbAndMissingArgument) {
  EXPECT_EQ(test::RunCli("frobnicate").exit_code, 2);
  EXPECT_EQ(test::RunCli("run").exit_code, 2);
  for (const std::string verb : {"run", "validate", "list"}) {
    const auto r = test::RunCli(verb + " --help");
    EXPECT_EQ(r.exit_code, 0) << verb;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << verb << ": " << r.out;
  }
}

}  // namespace
}  // namespace fb
