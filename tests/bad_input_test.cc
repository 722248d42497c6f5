// Bad input at the program's boundary, end to end through the CLI: whatever the
// input, forcebench ends with exit 2 and exactly one line on stderr that names the place (the
// file and JSON pointer, or the argument), and writes nothing that looks like a result.
// Families: numbers a double cannot hold, text that is not UTF-8, nesting too deep, paths that
// cannot be opened, broken model files, --set into /variants, messages blamed on the right
// place, user text that would break the one-line rule, the command line itself, limits
// checked before the first run (memory, disk) and output folders that cannot be written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/text.h"
#include "fuzz/scenario_fuzz.h"
#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;

const std::string kValid = R"({
  "schema_version": 1,
  "name": "valid",
  "control": {"controller": {"type": "ahi", "preset": "paper-sim"}},
  "task": {"duration_s": 0.2, "tracking_start_s": 0.1}
})";

const std::string kVariants = R"({
  "schema_version": 1,
  "name": "vars",
  "control": {"controller": {"type": "ahi", "preset": "paper-sim"}},
  "task": {"duration_s": 0.2, "tracking_start_s": 0.1},
  "variants": [{"name": "a"}, {"name": "b", "task": {"force_N": 20}}]
})";

const std::string kDahi = R"({
  "schema_version": 1,
  "name": "dahi",
  "control": {"controller": {"type": "dahi", "preset": "paper-sim", "mode": "exp"}},
  "task": {"duration_s": 0.2, "tracking_start_s": 0.1}
})";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

// kValid with key: value added to the top level.
std::string WithTop(const std::string& key_value) {
  return Replace(kValid, "\"task\"", key_value + ", \"task\"");
}
std::string WithTask(const std::string& key_value) {
  return Replace(kValid, "\"duration_s\"", key_value + ", \"duration_s\"");
}
std::string Nested(int depth, const std::string& open, const std::string& inner,
                   const std::string& close) {
  std::string s;
  for (int i = 0; i < depth; ++i) s += open;
  s += inner;
  for (int i = 0; i < depth; ++i) s += close;
  return s;
}
std::string Digits(int n) { return std::string(static_cast<std::size_t>(n), '7'); }

struct Case {
  Case(std::string name_, std::string file_, std::vector<std::string> sets_, std::string expect_,
       std::string scenario_ = "{dir}/case.json", std::string args_ = "", std::string env_ = "",
       bool names_file_ = true)
      : name(std::move(name_)),
        file(std::move(file_)),
        sets(std::move(sets_)),
        expect(std::move(expect_)),
        scenario(std::move(scenario_)),
        args(std::move(args_)),
        env(std::move(env_)),
        names_file(names_file_) {}
  std::string name;
  std::string file;               // scenario text written to {dir}/case.json; "" writes none
  std::vector<std::string> sets;  // --set arguments (given quoted)
  std::string expect;             // a substring of the message
  std::string scenario = "{dir}/case.json";  // the scenario argument
  std::string args;                          // more arguments, shell syntax, {dir} replaced
  std::string env;                           // assignments before the command, {dir} replaced
  bool names_file = true;                    // the message names the scenario argument
  bool run_too = true;                       // also through `run --out`
  bool has_scenario = true;                  // false: args is the whole command line
  std::vector<std::string> absent;           // paths ({dir} replaced) that must not exist
  std::function<void(const std::string& dir)> prepare;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string Expand(std::string s, const std::string& dir) {
  for (std::size_t p; (p = s.find("{dir}")) != std::string::npos;) s.replace(p, 5, dir);
  return s;
}

void Symlink(const std::string& target, const std::string& link) {
  ASSERT_EQ(symlink(target.c_str(), link.c_str()), 0) << link;
}

// A models folder with the real models, then `file` replaced by `content`.
std::function<void(const std::string&)> ModelsWith(const std::string& file,
                                                   const std::string& content) {
  return [=](const std::string& dir) {
    fs::create_directories(dir + "/models");
    for (const auto& e : fs::directory_iterator(test::SourceDir() + "/models"))
      fs::copy_file(e.path(), dir + "/models/" + e.path().filename().string());
    test::WriteFile(dir + "/models/" + file, content);
  };
}

// A file, and the folders it needs.
void WriteMaking(const std::string& path, const std::string& content) {
  fs::create_directories(fs::path(path).parent_path());
  test::WriteFile(path, content);
}

std::string Truncated(const std::string& model, std::size_t bytes) {
  return test::ReadFile(test::SourceDir() + "/models/" + model).substr(0, bytes);
}

std::vector<Case> Cases() {
  const std::string v = kValid;
  std::vector<Case> c;
  // Numbers beyond the range of a double: a file, a --set value, inside arrays and variants.
  c.push_back({"number_1e999",
               Replace(v, "0.2,", "1e999,"),
               {},
               "/task/duration_s: the number 1e999 is beyond the range of a double"});
  c.push_back({"number_minus_1e999",
               WithTask("\"force_N\": -1e999"),
               {},
               "/task/force_N: the number -1e999 is beyond the range"});
  c.push_back({"number_400_digits",
               WithTask("\"force_N\": " + Digits(400)),
               {},
               "/task/force_N: the number 7777"});
  c.push_back({"number_seed_1e999", WithTop("\"seed\": 1e999"), {}, "/seed: the number 1e999"});
  c.push_back({"number_schema_version",
               Replace(v, "\"schema_version\": 1", "\"schema_version\": 1e400"),
               {},
               "/schema_version: the number 1e400"});
  c.push_back({"number_in_variant",
               WithTop(R"("variants": [{"name": "a"}, {"name": "b", "seed": 4e1000}])"),
               {},
               "/variants/1/seed: the number 4e1000"});
  c.push_back({"number_whole_file", "1e999", {}, "the number 1e999 is beyond"});
  c.push_back({"number_set_1e999",
               v,
               {"/task/force_N=1e999"},
               "--set: /task/force_N: the number 1e999 is beyond",
               "{dir}/case.json",
               "",
               "",
               false});
  c.push_back({"number_set_400_digits",
               v,
               {"/task/force_N=" + Digits(400)},
               "--set: /task/force_N: the number 7777",
               "{dir}/case.json",
               "",
               "",
               false});
  c.push_back({"number_set_in_object",
               v,
               {R"(/task={"force_N": -1e999})"},
               "--set: /task/force_N: the number -1e999",
               "{dir}/case.json",
               "",
               "",
               false});
  c.push_back({"number_set_in_variants",
               v,
               {R"(/variants=[{"name": "a", "seed": 1e999}])"},
               "--set: /variants/0/seed: the number 1e999",
               "{dir}/case.json",
               "",
               "",
               false});
  c.push_back({"number_seed_above_uint64",
               WithTop("\"seed\": 18446744073709551616"),
               {},
               "/seed: expected a whole number in [0, 18446744073709551615], got 1.8446"});

  // Text that is not UTF-8 (only --set can carry it; the parser rejects it in files).
  for (const auto& [name, set] : std::vector<std::pair<std::string, std::string>>{
           {"utf8_number_key", "/task/force_N=\xff"},
           {"utf8_description", "/description=\xff\xfe"},
           {"utf8_description_quoted", "/description=\"caf\xe9\""},
           {"utf8_pointer", "/task/\xff=1"},
           {"utf8_overlong", "/description=\xc0\xaf"},
           {"utf8_surrogate", "/description=\xed\xa0\x80"},
           {"utf8_cut_sequence", "/description=abc\xe2\x82"},
           {"utf8_camera",
            "/outputs/frames_camera=si\xf5"
            "de"}})
    c.push_back({name, v, {set}, "not valid UTF-8", "{dir}/case.json", "", "", false});
  c.push_back({"utf8_in_file_string",
               WithTop("\"description\": \"caf\xe9\""),
               {},
               "invalid JSON: syntax error while parsing value - invalid string: ill-formed UTF-8 "
               "byte; last read: '\"caf\\xE9"});
  c.push_back({"utf8_in_file_key",
               WithTask("\"forc\xfe\": 3"),
               {},
               "invalid JSON: syntax error while parsing object key - invalid string: "
               "ill-formed UTF-8 byte; last read: '\"forc\\xFE'"});

  // Nesting deeper than the parser allows, where a number, the seed or a string belongs.
  const std::string deep = "nested deeper than 64 levels";
  c.push_back({"deep_seed",
               WithTop("\"seed\": " + Nested(100000, "[", "", "]")),
               {},
               "/seed/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0"});
  c.push_back({"deep_number",
               WithTask("\"force_N\": " + Nested(100000, "{\"a\":", "1", "}")),
               {},
               "/task/force_N/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a/a"});
  c.push_back(
      {"deep_description", WithTop("\"description\": " + Nested(100000, "[", "1", "]")), {}, deep});
  c.push_back(
      {"deep_in_variant",
       WithTop("\"variants\": [{\"name\": \"a\", \"seed\": " + Nested(100000, "[", "", "]") + "}]"),
       {},
       "/variants/0/seed/0/0/0/0/0"});
  c.push_back({"deep_65_levels", WithTop("\"seed\": " + Nested(65, "[", "", "]")), {}, deep});
  c.push_back({"deep_set_seed",
               v,
               {"/seed=" + Nested(20000, "[", "", "]")},
               "--set: /seed/0/0/0/0",
               "{dir}/case.json",
               "",
               "",
               false});
  c.push_back({"deep_set_object",
               v,
               {"/task/force_N=" + Nested(20000, "{\"b\":", "2", "}")},
               "--set: /task/force_N/b/b/b/b",
               "{dir}/case.json",
               "",
               "",
               false});
  c.push_back({"shallow_nesting_is_a_type_error",
               WithTop("\"seed\": " + Nested(60, "[", "", "]")),
               {},
               "/seed: expected a whole number in [0, 18446744073709551615], got an array"});

  // Scenario paths that cannot be opened: no file-system call may throw past the boundary.
  Case loop{"path_symlink_loop", "", {}, "loop.json: cannot open the file (Too many levels"};
  loop.scenario = "{dir}/loop.json";
  loop.prepare = [](const std::string& d) {
    Symlink(d + "/loop.json", d + "/loop2.json");
    Symlink(d + "/loop2.json", d + "/loop.json");
  };
  c.push_back(loop);
  Case longpath{"path_5000_characters", "", {}, "cannot open the file (File name too long)"};
  longpath.scenario = "{dir}/" + std::string(5000, 'p') + ".json";
  longpath.names_file = false;  // elided in the middle: the message stays bounded
  c.push_back(longpath);
  Case longfolder = longpath;
  longfolder.name = "path_5000_character_folder";
  longfolder.scenario = "{dir}/" + std::string(5000, 'q') + "/";
  c.push_back(longfolder);
  Case dangling{"path_dangling_link", "", {}, "gone.json: cannot open the file (No such file"};
  dangling.scenario = "{dir}/gone.json";
  dangling.prepare = [](const std::string& d) { Symlink(d + "/nowhere", d + "/gone.json"); };
  c.push_back(dangling);
  Case loop_in_folder{"path_symlink_loop_in_folder", "", {}, "cannot open the file (Too many"};
  loop_in_folder.scenario = "{dir}/suite";
  loop_in_folder.prepare = [](const std::string& d) {
    fs::create_directories(d + "/suite");
    Symlink(d + "/suite/a.json", d + "/suite/a.json");
  };
  c.push_back(loop_in_folder);
  Case json_folder{"path_folder_named_json_in_folder", "", {}, "the folder holds no .json"};
  json_folder.scenario = "{dir}/suite";
  json_folder.prepare = [](const std::string& d) { fs::create_directories(d + "/suite/x.json"); };
  c.push_back(json_folder);
  Case empty_arg{"path_empty_argument", "", {}, "a scenario argument is empty"};
  empty_arg.scenario = "";
  empty_arg.names_file = false;
  c.push_back(empty_arg);
  Case huge{"path_file_too_large", "", {}, "larger than 16 MB"};
  huge.scenario = "{dir}/huge.json";
  huge.prepare = [](const std::string& d) {
    test::WriteFile(d + "/huge.json", std::string(17u << 20, ' '));
  };
  c.push_back(huge);
  Case newline_path{"path_with_a_newline", "{", {}, "invalid JSON"};
  newline_path.scenario = "{dir}/two\nlines.json";
  newline_path.prepare = [](const std::string& d) { test::WriteFile(d + "/two\nlines.json", "{"); };
  c.push_back(newline_path);

  // Broken model files under FORCEBENCH_MODELS: one line naming the model file, never abort.
  const std::string arm = test::ReadFile(test::SourceDir() + "/scenarios/arm-sim/plane.json");
  const std::string models = "FORCEBENCH_MODELS={dir}/models";
  auto model_case = [&](std::string name, std::string file, std::string content,
                        std::string scenario, std::string expect) {
    Case m{std::move(name), std::move(scenario), {}, std::move(expect)};
    m.env = models;
    m.names_file = false;  // the message names the model file
    m.prepare = ModelsWith(file, content);
    c.push_back(m);
  };
  model_case("model_empty_slider", "slider.xml", "", v,
             "/models/slider.xml: the model file is empty");
  // The workpiece is pasted in before MuJoCo sees the text: a model cut short has no
  // </worldbody> to take it.
  const std::string slider_xml = test::ReadFile(test::SourceDir() + "/models/slider.xml");
  model_case("model_truncated_slider", "slider.xml", Truncated("slider.xml", 300), v,
             "/models/slider.xml: cannot merge the workpiece: the model has no </worldbody>");
  model_case("model_half_slider", "slider.xml", Truncated("slider.xml", slider_xml.size() / 2), v,
             "/models/slider.xml: cannot merge the workpiece: the model has no </worldbody>");
  model_case("model_binary_slider", "slider.xml", std::string("\xff\xfe\x00<mujoco", 10), v,
             "/models/slider.xml: cannot merge the workpiece: the model has no </worldbody>");
  model_case("model_unclosed_slider", "slider.xml",
             slider_xml.substr(0, slider_xml.find("</actuator>")) +
                 slider_xml.substr(slider_xml.find("</actuator>") + 11),
             v, "/models/slider.xml: MuJoCo rejected the model: XML parse error");
  model_case("model_empty_arm", "arm.xml", "", arm, "/models/arm.xml: the model file is empty");
  model_case("model_truncated_arm", "arm.xml", Truncated("arm.xml", 700), arm,
             "/models/arm.xml: cannot merge the workpiece: the model has no </worldbody>");
  Case model_folder{"model_is_a_folder", v, {}, "/models/slider.xml: is a folder"};
  model_folder.env = models;
  model_folder.names_file = false;
  model_folder.prepare = [](const std::string& d) {
    fs::create_directories(d + "/models/slider.xml");
  };
  c.push_back(model_folder);
  Case model_loop{"model_symlink_loop", v, {}, "/models/slider.xml: model file not found"};
  model_loop.env = models;
  model_loop.names_file = false;
  model_loop.prepare = [](const std::string& d) {
    fs::create_directories(d + "/models");
    Symlink(d + "/models/slider.xml", d + "/models/slider.xml");
  };
  c.push_back(model_loop);

  // --set into /variants works exactly as the same value in the file would.
  const std::string vs = kVariants;
  c.push_back({"set_variant_name_invalid",
               vs,
               {"/variants/0/name=../x"},
               "/variants/0/name: \"../x\" is not a valid name"});
  c.push_back({"set_variant_name_duplicate",
               vs,
               {"/variants/1/name=a"},
               "/variants/1/name: duplicate variant \"a\""});
  c.push_back({"set_variants_empty_object",
               vs,
               {"/variants={}"},
               "/variants: expected a non-empty array of objects, got an empty object (the value "
               "comes from --set /variants)"});
  c.push_back({"set_variants_empty_array",
               v,
               {"/variants=[]"},
               "/variants: expected a non-empty array of objects, got an empty array"});
  c.push_back({"set_variants_number",
               v,
               {"/variants=3"},
               "/variants: expected a non-empty array of objects, got 3"});
  c.push_back({"set_variant_value_out_of_range",
               vs,
               {"/variants/0/task/force_N=-3"},
               "/variants/0/task/force_N: -3 is out of range; allowed [0.001, 10000] (the value "
               "comes from --set /variants/0/task/force_N)"});
  c.push_back({"set_variant_unknown_key",
               vs,
               {"/variants/1/colour=1"},
               "/variants/1/colour: unknown key; a variant may set"});
  c.push_back({"set_variant_whole_list",
               v,
               {R"(/variants=[{"name": "a", "task": {"force_N": 0}}])"},
               "/variants/0/task/force_N: 0 is out of range"});
  Case beyond{"set_variant_index_beyond",
              vs,
              {"/variants/7/name=x"},
              "--set /variants/7/name: /variants is an array of 2 in"};
  c.push_back(beyond);
  c.push_back({"set_variant_index_not_a_number",
               vs,
               {"/variants/first/name=x"},
               "--set /variants/first/name: /variants is an array of 2 in"});
  c.push_back({"set_variant_no_name",
               vs,
               {R"(/variants/2={"seed": 3})"},
               "/variants/2/name: missing; every variant has a name"});

  // An error in a variant's own value names /variants/N; the rest of the place as before.
  c.push_back({"variant_value",
               Replace(vs, "\"force_N\": 20", "\"force_N\": -3"),
               {},
               "/variants/1/task/force_N: -3 is out of range"});
  c.push_back({"variant_typed_controller",
               Replace(vs, "\"task\": {\"force_N\": 20}",
                       "\"control\": {\"controller\": {\"type\": \"ahi\", \"sigma\": 0.9}}"),
               {},
               "/variants/1/control/controller/sigma: 0.9 breaks the stability bound"});
  c.push_back({"variant_section_not_object",
               Replace(vs, "{\"force_N\": 20}", "\"fast\""),
               {},
               "/variants/1/task: expected an object, got the string \"fast\""});
  c.push_back({"variant_seed",
               Replace(vs, "{\"name\": \"a\"}", "{\"name\": \"a\", \"seed\": -4}"),
               {},
               "/variants/0/seed: expected a whole number in [0, 18446744073709551615], got -4"});
  c.push_back({"variant_unknown_task_key",
               Replace(vs, "{\"force_N\": 20}", "{\"force_N\": 20, \"forse_N\": 1}"),
               {},
               "/variants/1/task/forse_N: unknown key"});
  c.push_back({"variant_set_wins_and_says_so",
               vs,
               {"/task/force_N=-1"},
               "vars.json: /task/force_N: -1 is out of range; allowed [0.001, 10000] (the value "
               "comes from --set /task/force_N)"});
  c.back().scenario = "{dir}/vars.json";
  c.back().prepare = [](const std::string& d) { test::WriteFile(d + "/vars.json", kVariants); };

  // Messages that pointed to the wrong place or said something false.
  c.push_back({"seed_negative",
               WithTop("\"seed\": -1"),
               {},
               "/seed: expected a whole number in [0, 18446744073709551615], got -1"});
  c.push_back({"seed_fraction",
               WithTop("\"seed\": 1.5"),
               {},
               "/seed: expected a whole number in [0, 18446744073709551615], got 1.5"});
  c.push_back(
      {"seed_string",
       WithTop("\"seed\": \"7\""),
       {},
       "/seed: expected a whole number in [0, 18446744073709551615], got the string \"7\""});
  c.push_back({"mode_unknown_with_preset",
               Replace(kDahi, "\"exp\"", "\"expo\""),
               {},
               "/control/controller/mode: \"expo\" is not allowed; expected one of: recip, exp"});
  c.push_back({"mode_unknown_with_preset_from_set",
               kDahi,
               {"/control/controller/mode=linear"},
               "/control/controller/mode: \"linear\" is not allowed; expected one of: recip, exp "
               "(the value comes from --set /control/controller/mode)"});
  c.push_back({"description_not_a_string",
               WithTop("\"description\": 3"),
               {},
               "/description: expected a string, got 3"});
  c.push_back({"set_duplicate_key_in_value",
               v,
               {R"(/task={"force_N": 1, "force_N": 2})"},
               "--set: /task/force_N: duplicate key \"force_N\"",
               "{dir}/case.json",
               "",
               "",
               false});
  c.push_back({"set_object_names_its_key",
               v,
               {R"(/task={"force_N": -2})"},
               "/task/force_N: -2 is out of range; allowed [0.001, 10000] (the value comes from "
               "--set /task)"});

  // User text that would break the one-line rule is escaped; long text is elided.
  c.push_back({"newline_in_name",
               Replace(v, "\"valid\"", "\"two\\nlines\""),
               {},
               "/name: \"two\\nlines\" is not a valid name"});
  c.push_back({"newline_in_key", WithTask("\"force\\nN\": 3"), {}, "/task/force\\nN: unknown key"});
  c.push_back({"tab_in_top_key", WithTop("\"\\t\": 3"), {}, "/\\t: unknown key"});
  c.push_back({"escape_in_controller",
               Replace(v, "\"ahi\"", "\"\\u001b[31mred\""),
               {},
               "unknown controller \"\\u001B[31mred\""});
  c.push_back({"newline_in_preset",
               Replace(v, "paper-sim", "paper\\r\\nsim"),
               {},
               "/control/controller/preset: no preset \"paper\\r\\nsim\""});
  c.push_back({"newline_in_variant_name",
               Replace(kVariants, "\"b\"", "\"b\\nc\""),
               {},
               "/variants/1/name: \"b\\nc\" is not a valid name"});
  c.push_back({"newline_in_duplicate_key",
               WithTask("\"x\\ny\": 1, \"x\\ny\": 2"),
               {},
               "/task/x\\ny: duplicate key \"x\\ny\""});
  c.push_back({"newline_in_set_pointer", v, {"/task/a\nb=1"}, "/task/a\\nb: unknown key"});
  c.push_back({"newline_in_set_name", v, {"/name=a\nb"}, "/name: \"a\\nb\" is not a valid name"});
  c.push_back({"control_char_in_choice",
               v,
               {"/physics/integrator=RK\x01"},
               "/physics/integrator: \"RK\\u0001\" is not allowed"});
  c.push_back({"line_separator_in_name",
               Replace(v, "\"valid\"", "\"a\\u2028b\""),
               {},
               "/name: \"a\\u2028b\" is not a valid name"});
  c.push_back({"long_key",
               WithTask("\"" + std::string(100000, 'k') + "\": 1"),
               {},
               "kkkkkkkkkk...kkkkkkkkkk"});
  c.push_back({"long_name",
               Replace(v, "\"valid\"", "\"" + std::string(100000, 'n') + "\""),
               {},
               "/name: \"nnnnnnnnnn"});

  // The command line itself.
  auto cli_case = [&](std::string name, std::string args, std::string expect) {
    Case a{std::move(name), v, {}, std::move(expect)};
    a.has_scenario = false;
    a.args = std::move(args);
    a.names_file = false;
    a.run_too = false;
    c.push_back(a);
  };
  cli_case("unknown_command", "frobnicate",
           "unknown command \"frobnicate\"; the commands are: run");
  cli_case("unknown_command_like_a_file", "scenarios/x.json",
           "unknown command \"scenarios/x.json\"");
  cli_case("unknown_option", "run --bogus {dir}/case.json",
           "run: unknown option --bogus; see forcebench help run");
  cli_case("unknown_option_close_to_one", "run --quite {dir}/case.json",
           "run: unknown option --quite (did you mean --quiet?); see forcebench help run");
  cli_case("run_without_scenario", "run", "run: SCENARIO is required; see forcebench help run");
  cli_case("validate_without_scenario", "validate --print", "validate: SCENARIO is required");
  cli_case("out_empty", "run {dir}/case.json --out ''", "--out: the output folder name is empty");
  cli_case("out_missing_value", "run {dir}/case.json --out", "run: --out: 1 required DIR missing");
  cli_case("set_without_pointer", "validate {dir}/case.json --set force_N=3",
           "--set force_N=3: expected /json/pointer=VALUE");
  cli_case("set_bad_pointer", "validate {dir}/case.json --set '/task/~2=3'",
           "--set /task/~2: not a JSON pointer");

  // Limits checked before the first run (Prepare's estimate): a series that cannot be held in
  // memory is refused by validate and run alike, with the estimate; what would not fit on the
  // output folder's file system is refused by run, before anything is written.
  const std::string long_fast = "\"duration_s\": 36000, \"tracking_start_s\": 1";
  const std::string fast_period =
      R"("control": {"period_s": 0.0001, "controller": {"type": "ahi", "preset": "paper-sim"}},)"
      R"( "physics": {"timestep_s": 0.0001},)";
  c.push_back({"limit_series_memory",
               Replace(Replace(v, "\"duration_s\": 0.2, \"tracking_start_s\": 0.1", long_fast),
                       R"("control": {"controller": {"type": "ahi", "preset": "paper-sim"}},)",
                       fast_period),
               {},
               "/task/duration_s: run valid: 36000 s at a 0.0001 s control period is 360000000 "
               "rows x 20 columns of time series, about 57.6 GB in memory (and 101 GB of CSV "
               "text on disk), beyond the limit of"});
  c.push_back({"limit_series_memory_from_set",
               v,
               {"/task/duration_s=36000", "/control/period_s=0.0001", "/physics/timestep_s=0.0001"},
               "/task/duration_s: run valid: 36000 s at a 0.0001 s control period is 360000000 "
               "rows x 20 columns"});
  c.push_back({"limit_series_memory_in_variant",
               Replace(kVariants, "{\"force_N\": 20}", "{\"force_N\": 20, " + long_fast + "}"),
               {"/control/period_s=0.0001", "/physics/timestep_s=0.0001"},
               "vars.json: /task/duration_s: run vars-b: 36000 s at a 0.0001 s control period"});
  c.back().scenario = "{dir}/vars.json";
  c.back().prepare = [=](const std::string& d) {
    test::WriteFile(d + "/vars.json", Replace(kVariants, "{\"force_N\": 20}",
                                              "{\"force_N\": 20, " + long_fast + "}"));
  };
  // 10 h of 1280 x 960 frames at 250 per second: terabytes, on no test machine's disk.
  const std::string frames_big =
      "--set /outputs/frames_per_s=250 --set /outputs/frames_width_px=1280 "
      "--set /outputs/frames_height_px=960 --set /task/duration_s=36000";
  cli_case("limit_frames_disk", "run {dir}/case.json --frames " + frames_big + " --out {dir}/out",
           "{dir}/out/valid: not enough free disk space: run valid would write about 2.77 TB "
           "(timeseries.csv about 2.52 GB, 9000000 frames about 2.76 TB), but the file system "
           "of {dir} has ");
  cli_case("limit_frames_disk_from_scenario",
           "run {dir}/case.json --set /outputs/frames=true " + frames_big + " --out {dir}/out",
           "9000000 frames about 2.76 TB");
  cli_case("limit_frames_disk_many_runs",
           "run {dir}/vars.json --video " + frames_big + " --out {dir}/out",
           "{dir}/out/vars-a: not enough free disk space: 2 output folders would take about 5.53 "
           "TB (the largest, run vars-a, 2.77 TB: timeseries.csv about 2.52 GB, 9000000 frames "
           "about 2.76 TB)");
  c.back().prepare = [](const std::string& d) { test::WriteFile(d + "/vars.json", kVariants); };

  // Every output folder of the invocation is checked before the first run.
  cli_case("out_component_is_a_file", "run {dir}/case.json --out {dir}/blocker/res",
           "{dir}/blocker/res/valid: the output folder of run valid cannot be created: "
           "{dir}/blocker is a file, not a folder");
  c.back().prepare = [](const std::string& d) { test::WriteFile(d + "/blocker", "x"); };
  cli_case("out_run_folder_is_a_file", "run {dir}/case.json --out {dir}/res",
           "{dir}/res/valid: the output folder of run valid cannot be created: {dir}/res/valid "
           "is a file, not a folder");
  c.back().prepare = [](const std::string& d) { WriteMaking(d + "/res/valid", "x"); };
  cli_case("out_second_run_blocked", "run {dir}/vars.json --out {dir}/res",
           "{dir}/res/vars-b: the output folder of run vars-b cannot be created: {dir}/res/vars-b "
           "is a file, not a folder");
  c.back().prepare = [](const std::string& d) {
    test::WriteFile(d + "/vars.json", kVariants);
    WriteMaking(d + "/res/vars-b", "x");
  };
  c.back().absent = {"{dir}/res/vars-a"};  // the first run did not run
  cli_case("out_second_file_blocked", "run {dir}/case.json {dir}/vars.json --out {dir}/res",
           "{dir}/res/vars-a: the output folder of run vars-a cannot be created: "
           "{dir}/res/vars-a is a file");
  c.back().prepare = [](const std::string& d) {
    test::WriteFile(d + "/vars.json", kVariants);
    WriteMaking(d + "/res/vars-a", "x");
  };
  c.back().absent = {"{dir}/res/valid", "{dir}/res/vars-b"};
  cli_case("out_parent_not_writable", "run {dir}/case.json --out /sys/forcebench-bad-input",
           "/sys/forcebench-bad-input/valid: the output folder of run valid cannot be created "
           "in /sys: ");
  cli_case("out_name_too_long", "run {dir}/case.json --out {dir}/" + std::string(300, 'o'),
           "the output folder of run valid cannot be created: ");
  cli_case("out_symlink_loop", "run {dir}/case.json --out {dir}/loop/res",
           "{dir}/loop/res/valid: the output folder of run valid cannot be created: "
           "{dir}/loop/res/valid: Too many levels of symbolic links");
  c.back().prepare = [](const std::string& d) { Symlink(d + "/loop", d + "/loop"); };
  cli_case("out_lock_is_a_folder", "run {dir}/case.json --out {dir}/res",
           "{dir}/res/valid: the output folder of run valid cannot be written: its lock file "
           "{dir}/res/valid/.forcebench.lock cannot be opened (Is a directory)");
  c.back().prepare = [](const std::string& d) {
    fs::create_directories(d + "/res/valid/.forcebench.lock");
  };

  // The same for a sweep: its folder and every task's, before tasks.jsonl is written.
  const auto sweep_file = [](const std::string& d, const std::string& set) {
    test::WriteFile(d + "/sw.json", R"({"schema_version": 1, "name": "sw", "base": [{"file": ")" +
                                        d + R"(/case.json"}], )" + set +
                                        R"("axes": [{"pointer": "/seed", "values": [1, 2]}],)"
                                        R"( "metrics": [{"name": "rmse_N", "pointer": )"
                                        R"("/force_true/tracking/rmse_N"}],)"
                                        R"( "objectives": [{"metric": "rmse_N"}]})");
  };
  cli_case("sweep_out_component_is_a_file", "sweep {dir}/sw.json --out {dir}/blocker",
           "{dir}/blocker/sw: the output folder of sweep sw cannot be created: {dir}/blocker is a "
           "file, not a folder");
  c.back().prepare = [=](const std::string& d) {
    sweep_file(d, "");
    test::WriteFile(d + "/blocker", "x");
  };
  cli_case("sweep_task_folder_is_a_file", "sweep {dir}/sw.json --out {dir}/res",
           "{dir}/res/sw/runs/valid_seed2: the output folder of task valid_seed2 cannot be "
           "created: {dir}/res/sw/runs/valid_seed2 is a file, not a folder");
  c.back().prepare = [=](const std::string& d) {
    sweep_file(d, "");
    WriteMaking(d + "/res/sw/runs/valid_seed2", "x");
  };
  c.back().absent = {"{dir}/res/sw/tasks.jsonl", "{dir}/res/sw/runs/valid_seed1"};
  cli_case("sweep_parent_not_writable", "sweep {dir}/sw.json --out /sys/forcebench-bad-input",
           "/sys/forcebench-bad-input/sw: the output folder of sweep sw cannot be created in "
           "/sys: ");
  c.back().prepare = [=](const std::string& d) { sweep_file(d, ""); };
  cli_case("sweep_series_memory", "sweep {dir}/sw.json --out {dir}/res",
           "{dir}/sw.json: task valid_seed1: /task/duration_s: run valid_seed1: 36000 s at a "
           "0.0001 s control period is 360000000 rows");
  c.back().prepare = [=](const std::string& d) {
    sweep_file(d, R"("set": {"/task/duration_s": 36000, "/control/period_s": 0.0001,)"
                  R"( "/physics/timestep_s": 0.0001}, )");
  };
  c.back().absent = {"{dir}/res"};
  cli_case("sweep_out_empty", "sweep {dir}/sw.json --out ''",
           "--out: the output folder name is empty");
  c.back().prepare = [=](const std::string& d) { sweep_file(d, ""); };

  // Preset files (scenario/preset_file.h), named by path from the scenario or found by name in
  // a --presets folder: checked as strictly as scenarios, the message names the preset file.
  const std::string kPreset =
      R"({"name": "mine", "controller": "dahi", "mode": "exp", "derivation": "by hand",)"
      R"( "values": {"alpha_per_N": 0.3, "sigma_max": 0.04}})";
  const std::string by_path = Replace(kDahi, "\"paper-sim\"", "\"p.json\"");
  const auto preset_case = [&](std::string name, std::string preset, std::string expect) {
    Case a{std::move(name), by_path, {}, "{dir}/p.json: " + std::move(expect)};
    a.names_file = false;
    a.prepare = [preset](const std::string& d) { test::WriteFile(d + "/p.json", preset); };
    c.push_back(a);
  };
  preset_case("preset_unknown_key", Replace(kPreset, "\"values\"", "\"valeus\": 1, \"values\""),
              "/valeus: unknown key (did you mean values?); allowed keys here: name, controller, "
              "mode, derivation, "
              "values, scaling");
  preset_case("preset_unknown_parameter", Replace(kPreset, "alpha_per_N", "alpha"),
              "/values/alpha: not a parameter of controller \"dahi\"");
  preset_case("preset_wrong_type", Replace(kPreset, "0.3", "\"0.3\""),
              "/values/alpha_per_N: expected a number, got the string \"0.3\"");
  preset_case("preset_out_of_range", Replace(kPreset, "0.04", "1.5"),
              "/values/sigma_max: 1.5 is out of range; allowed [0, 1]");
  preset_case("preset_negative", Replace(kPreset, "0.3", "-0.3"),
              "/values/alpha_per_N: -0.3 is out of range; allowed [0, inf)");
  preset_case("preset_unknown_controller", Replace(kPreset, "\"dahi\"", "\"dahj\""),
              "/controller: unknown controller \"dahj\" (did you mean dahi?); registered: hi, ahi, "
              "dahi, pi (a plugin's controllers are registered with --plugin FILE");
  preset_case("preset_unknown_mode", Replace(kPreset, "\"exp\"", "\"expo\""),
              "/mode: \"expo\" is not allowed; expected one of: recip, exp");
  preset_case("preset_mode_in_values",
              Replace(kPreset, "\"sigma_max\"", "\"mode\": \"exp\", \"sigma_max\""),
              "/values/mode: the mode is the file's own \"mode\" key");
  preset_case("preset_missing_derivation", Replace(kPreset, "\"derivation\": \"by hand\",", ""),
              "/derivation: missing; every preset file has a derivation");
  preset_case("preset_name_is_a_path", Replace(kPreset, "\"mine\"", "\"mine.json\""),
              "/name: \"mine.json\" is not a valid preset name");
  preset_case("preset_not_an_object", "[1, 2]", ": expected a preset object, got an array");
  preset_case("preset_duplicate_key", Replace(kPreset, "\"sigma_max\"", "\"U\": 1, \"U\""),
              "/values/U: duplicate key");
  preset_case("preset_scaling_unknown_rule",
              Replace(kPreset, "}}",
                      R"(}, "scaling": {"force_N": 30, "period_s": 0.004,)"
                      R"( "rules": {"alpha_per_N": "f_d"}}})"),
              "/scaling/rules/alpha_per_N: got the string \"f_d\"; expected one of: 1/f_d, eq43, "
              "1/sigma_max");
  preset_case("preset_scaling_without_value",
              Replace(kPreset, "}}",
                      R"(}, "scaling": {"force_N": 30, "period_s": 0.004,)"
                      R"( "rules": {"beta_s_per_N": "1/f_d"}}})"),
              "/scaling/rules/beta_s_per_N: a scaled parameter needs its value at the reference "
              "point in /values");
  preset_case("preset_scaling_no_force",
              Replace(kPreset, "}}",
                      R"(}, "scaling": {"period_s": 0.004,)"
                      R"( "rules": {"alpha_per_N": "1/f_d"}}})"),
              "/scaling/force_N: missing; the reference point of the values");
  preset_case("preset_scaling_eq43_needs_b_d",
              Replace(kPreset, "}}",
                      R"(, "U": 2}, "scaling": {"force_N": 30, "period_s": 0.004,)"
                      R"( "rules": {"U": "eq43"}}})"),
              "/scaling/rules/U: rule \"eq43\" needs m_d_kg in /values");
  // The scenario's side: a file for another controller, a file that is not there, a name that
  // no folder has, a folder on the search path that is not there.
  c.push_back({"preset_file_for_other_mode",
               Replace(by_path, "\"exp\"", "\"recip\""),
               {},
               "/control/controller/preset: preset file \"p.json\" is for controller \"dahi\" "
               "in mode \"exp\", not \"dahi\" in mode \"recip\""});
  c.back().prepare = [=](const std::string& d) { test::WriteFile(d + "/p.json", kPreset); };
  c.push_back({"preset_file_missing", by_path, {}, "{dir}/p.json: "});
  c.back().names_file = false;
  c.push_back({"preset_name_unknown",
               Replace(kDahi, "\"paper-sim\"", "\"mine\""),
               {},
               "/control/controller/preset: no preset \"mine\" for controller \"dahi\" in mode "
               "\"exp\" (forcebench list shows the presets)"});
  c.push_back({"preset_folder_bad_file",
               Replace(kDahi, "\"paper-sim\"", "\"mine\""),
               {},
               "{dir}/presets/bad.json: /values/beta: not a parameter of controller \"dahi\"",
               "{dir}/case.json",
               "--presets {dir}/presets"});
  c.back().names_file = false;
  c.back().prepare = [=](const std::string& d) {
    WriteMaking(d + "/presets/a.json", kPreset);
    test::WriteFile(d + "/presets/bad.json", Replace(kPreset, "alpha_per_N", "beta"));
  };
  c.push_back({"preset_folder_twice",
               Replace(kDahi, "\"paper-sim\"", "\"mine\""),
               {},
               "{dir}/presets/b.json: preset \"mine\" for dahi exp is also defined by "
               "{dir}/presets/a.json; one folder holds each preset once",
               "{dir}/case.json",
               "--presets {dir}/presets"});
  c.back().names_file = false;
  c.back().prepare = [=](const std::string& d) {
    WriteMaking(d + "/presets/a.json", kPreset);
    test::WriteFile(d + "/presets/b.json", kPreset);
  };
  c.push_back({"presets_option_not_a_folder",
               kDahi,
               {},
               "--presets {dir}/nothing: not a folder",
               "{dir}/case.json",
               "--presets {dir}/nothing"});
  c.back().names_file = false;
  c.push_back({"preset_path_env_missing_folder",
               Replace(kDahi, "\"paper-sim\"", "\"mine\""),
               {},
               "{dir}/nothing: preset folder not found (FORCEBENCH_PRESET_PATH, --presets)",
               "{dir}/case.json",
               "",
               "FORCEBENCH_PRESET_PATH={dir}/nothing"});
  c.back().names_file = false;
  // A scaled value that leaves its range (σ_max 0.05 at f_d = 30 N; U = 1/σ_max by the rule).
  c.push_back({"preset_scaled_out_of_range",
               Replace(kDahi, "\"exp\"", "\"recip\", \"sigma_max\": 0"),
               {},
               "/control/controller/U: inf (preset \"paper-sim\" scaled by 1/sigma_max) is out of "
               "range; allowed [0, inf)"});
  return c;
}

// The text libFuzzer starts from for a case (scripts/fuzz.sh seeds from these).
void WriteFuzzSeed(const Case& c) {
  const char* dir = std::getenv("FORCEBENCH_FUZZ_SEEDS");
  if (!dir || c.file.empty()) return;
  test::WriteFile(std::string(dir) + "/bad-" + c.name, fuzz::JoinFuzzInput({c.file, c.sets}));
}

bool HasMetrics(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return false;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename() == "metrics.json") return true;
  return false;
}

class BadInputCase : public ::testing::TestWithParam<Case> {};

TEST_P(BadInputCase, OneLineExitTwoNothingWritten) {
  const Case& c = GetParam();
  WriteFuzzSeed(c);
  const std::string dir = test::TempDir("bad-input");
  if (!c.file.empty()) test::WriteFile(dir + "/case.json", c.file);
  if (c.prepare) c.prepare(dir);
  const std::string scenario = Expand(c.scenario, dir);
  std::string sets;
  for (const std::string& s : c.sets) sets += " --set " + test::ShellQuote(s);
  std::vector<std::string> verbs = {"validate"};
  if (c.run_too) verbs.push_back("run");
  for (const std::string& verb : verbs) {
    const std::string out = dir + "/out";
    std::string args = Expand(c.args, dir) + sets;
    if (c.has_scenario) args = verb + " " + test::ShellQuote(scenario) + " " + args;
    if (verb == "run" && c.args.find("--out") == std::string::npos)
      args += " --out " + test::ShellQuote(out);
    const bool root_had_run = fs::exists("/valid");  // where --out '' would write
    const test::CliResult r = test::RunCli(args, Expand(c.env, dir));
    SCOPED_TRACE(verb);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const std::string expect = Expand(c.expect, dir);
    EXPECT_NE(r.err.find(expect), std::string::npos)
        << "expected: " << expect << "\ngot:      " << r.err.substr(0, 3000);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << r.err;
    EXPECT_EQ(r.err.rfind("forcebench: error: ", 0), 0u) << r.err;
    EXPECT_LE(r.err.size(), 2100u) << "bounded";
    if (c.names_file) {
      EXPECT_NE(r.err.find(OneLine(scenario)), std::string::npos) << "names the file: " << r.err;
    }
    EXPECT_FALSE(HasMetrics(out)) << "a bad input wrote a result";
    EXPECT_FALSE(HasMetrics(dir)) << "a bad input wrote a result";
    for (const std::string& p : c.absent)
      EXPECT_FALSE(fs::exists(Expand(p, dir))) << "a bad input wrote " << Expand(p, dir);
    EXPECT_FALSE(fs::exists(out)) << "a bad input created the output folder";
    EXPECT_TRUE(root_had_run || !fs::exists("/valid")) << "--out '' wrote at the root";
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Boundary, BadInputCase, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

TEST(BadInputSuite, HasSeventyCases) { EXPECT_GE(Cases().size(), 70u); }

// A failed write to stdout is a failure, for the resolved echo and for the plain list.
TEST(BadInputOutput, FullStdoutFails) {
  const std::string dir = test::TempDir("full");
  // Long enough for a stability verdict, so that validate has nothing to warn about.
  test::WriteFile(dir + "/v.json", Replace(kValid, "\"duration_s\": 0.2", "\"duration_s\": 2.2"));
  for (const std::string flags : {"--print", ""}) {
    const std::string cmd = "'" + test::CliPath() + "' validate '" + dir + "/v.json' " + flags +
                            " >/dev/full 2>'" + dir + "/err'";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << flags;
    const std::string err = test::ReadFile(dir + "/err");
    EXPECT_EQ(err, "forcebench: error: cannot write to standard output (No space left on device)\n")
        << flags;
  }
  fs::remove_all(dir);
}

// Values the loader takes as the file means them: -0 is a seed of 0, --set renames a variant, a
// folder named *.json is a folder.
TEST(BadInputOutput, MinusZeroSeedIsZero) {
  const std::string dir = test::TempDir("seed");
  test::WriteFile(dir + "/v.json", WithTop("\"seed\": -0"));
  const auto r = test::RunCli("validate --print '" + dir + "/v.json'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"seed\": 0,"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(BadInputOutput, SetRenamesAVariant) {
  const std::string dir = test::TempDir("rename");
  test::WriteFile(dir + "/vars.json", kVariants);
  const auto r = test::RunCli("validate '" + dir + "/vars.json' --set /variants/0/name=zzz");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ok vars-zzz"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("ok vars-a "), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(BadInputOutput, FolderNamedJsonIsSkippedBesideScenarios) {
  const std::string dir = test::TempDir("jsonfolder");
  fs::create_directories(dir + "/suite/x.json");
  test::WriteFile(dir + "/suite/v.json", kValid);
  const auto r = test::RunCli("validate '" + dir + "/suite'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ok valid"), std::string::npos) << r.out;
  const auto direct = test::RunCli("validate '" + dir + "/suite/x.json/'");
  EXPECT_EQ(direct.exit_code, 2);
  EXPECT_NE(direct.err.find("x.json/: the folder holds no .json scenario"), std::string::npos)
      << direct.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fb
