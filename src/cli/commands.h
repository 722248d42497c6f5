// The forcebench verbs. Each registers its subcommand on the CLI11 app and returns the exit
// code through *exit_code when it runs. No simulation logic lives here.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "runner/run.h"
#include "runner/schema.h"
#include "scenario/scenario.h"

namespace fb {

void AddRunCommand(CLI::App& app, int* exit_code);
void AddValidateCommand(CLI::App& app, int* exit_code);
void AddListCommand(CLI::App& app, int* exit_code);
void AddBaselineCommand(CLI::App& app, int* exit_code);
void AddCheckCommand(CLI::App& app, int* exit_code);
void AddCompareCommand(CLI::App& app, int* exit_code);
void AddSweepCommand(CLI::App& app, int* exit_code);
void AddCheckControllerCommand(CLI::App& app, int* exit_code);
void AddTuneCommand(CLI::App& app, int* exit_code);
void AddBenchCommand(CLI::App& app, int* exit_code);
void AddNewCommand(CLI::App& app, int* exit_code);

// Shared helpers.
// Adds --presets DIR (repeatable) to a verb: folders searched for presets before the shipped
// ones, for this process and the workers it starts (scenario/preset_file.h).
void AddPresetsOption(CLI::App* cmd);
// Adds --plugin PATH (repeatable) to a verb that loads controllers: the plugins are loaded,
// with FORCEBENCH_PLUGINS, before the verb runs (main.cc).
void AddPluginOption(CLI::App* cmd);
// The plugin paths every --plugin gave, before or after the command.
std::vector<std::string>& PluginArguments();

// The scenario files of the arguments: a file as given, a folder as the scenarios below it
// (sorted; cli/file_kind.h tells them from the other files, which are counted in notes, one
// line per folder).
struct ScenarioPaths {
  std::vector<std::string> files;
  std::vector<std::string> notes;
};
ScenarioPaths ExpandScenarioPaths(const std::vector<std::string>& args);
// Loads every scenario of every file with the overrides; throws InputError on the first error,
// and for a file that is not a scenario (naming what it is and the verb that takes it). only:
// run-name patterns (see LoadScenarioFile); a pattern matching no run is an error naming the
// runs there are, and so is a run name that two files (or one file given twice) define. The
// notes of ExpandScenarioPaths go to stderr unless quiet.
std::vector<Scenario> LoadAll(const std::vector<std::string>& paths,
                              const std::vector<std::string>& set_args,
                              const std::vector<std::string>& only = {}, bool quiet = false);
// Prepares every scenario (each plant built once, every pre-run check), before any runs.
std::vector<PreparedRun> PrepareAll(const std::vector<Scenario>& scenarios);
// One line on stderr per scenario file whose runs are too short for a stability verdict,
// naming the shortest /task/duration_s that gives one (runner/report.h).
void WarnShortTracking(const std::vector<Scenario>& scenarios);

}  // namespace fb
