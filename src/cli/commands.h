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
// True for a *.json file that is a scenario: not a suite's claims file (claims.json) nor a
// baseline (*.baseline.json), which live beside the scenarios they check, nor a preset file
// (*.preset.json, or any file in a folder named presets).
bool IsScenarioFileName(const std::string& path);
// Adds --presets DIR (repeatable) to a verb: folders searched for presets before the shipped
// ones, for this process and the workers it starts (scenario/preset_file.h).
void AddPresetsOption(CLI::App* cmd);
// Expands folders into the scenario files below them (sorted, see IsScenarioFileName); keeps
// files as given.
std::vector<std::string> ExpandScenarioPaths(const std::vector<std::string>& args);
// Loads every scenario of every file with the overrides; throws InputError on the first error.
// only: run-name patterns (see LoadScenarioFile); a pattern matching no run is an error, and so
// is a run name that two files (or one file given twice) define.
std::vector<Scenario> LoadAll(const std::vector<std::string>& paths,
                              const std::vector<std::string>& set_args,
                              const std::vector<std::string>& only = {});
// Prepares every scenario (each plant built once, every pre-run check), before any runs.
std::vector<PreparedRun> PrepareAll(const std::vector<Scenario>& scenarios);

}  // namespace fb
