// forcebench validate SCENARIO... : load and check, no simulation.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "core/errors.h"

namespace fb {
namespace {

// "; preset paper-sim (FILE): alpha_per_N=0.3 (0.2 x 1.5 by 1/f_d) ..." for a scaled preset.
std::string PresetText(const Scenario& s) {
  const ControllerSection& c = s.controller;
  if (c.preset.empty()) return "";
  std::string t = "; preset " + c.preset + " (" + c.preset_source + ")";
  for (const ScaledPresetValue& v : c.scaled) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), " %s=%.6g (x%.6g by %s)", v.name.c_str(), v.value, v.factor,
                  v.rule.c_str());
    t += buf;
  }
  return t;
}

}  // namespace

void AddValidateCommand(CLI::App& app, int* exit_code) {
  struct Args {
    std::vector<std::string> scenarios, sets, only;
    bool print = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Load and check scenarios without simulating; warn when a run is too short for a "
      "stability verdict");
  cmd->add_option("SCENARIO", args->scenarios,
                  "scenario files or folders of them (a folder's other files are skipped)")
      ->type_name("")
      ->required();
  AddPresetsOption(cmd);
  AddPluginOption(cmd);
  cmd->add_option("--set", args->sets, "override a value: /json/pointer=VALUE; repeatable")
      ->type_name("POINTER=VALUE");
  cmd->add_option("--only", args->only, "check only the runs matching this shell pattern")
      ->type_name("PATTERN");
  cmd->add_flag("--print", args->print, "print each resolved scenario (every default filled)");
  cmd->callback([args, exit_code] {
    const std::vector<Scenario> all = LoadAll(args->scenarios, args->sets, args->only);
    for (const Scenario& s : all) {
      Prepare(s);  // builds the plant once: what only the model can tell
      if (args->print)
        std::printf("%s\n", s.resolved.dump(2).c_str());
      else
        std::printf("ok %s (%s)%s\n", s.name.c_str(), s.source.c_str(), PresetText(s).c_str());
    }
    WarnShortTracking(all);
    *exit_code = kExitOk;
  });
}

}  // namespace fb
