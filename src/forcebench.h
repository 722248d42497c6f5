// forcebench as a library: the one header a program that runs scenarios needs.
//
//   #include "forcebench.h"   // installed: <prefix>/include/forcebench/forcebench.h
//
//   std::vector<fb::Scenario> runs = fb::LoadScenarioFile("scenarios/paper-sim/plane.json");
//   fb::PreparedRun p = fb::Prepare(runs[0]);         // builds and checks; throws InputError
//   fb::RunOptions opt;
//   fb::RunResult r = fb::Simulate(p, opt);           // outcome is a value, never an exception
//   double overshoot = r.force_true.contact.overshoot_pct;
//   fb::WriteResult(runs[0], r, "results");           // results/<name>/, metrics.json last
//
// Link forcebench::forcebench (find_package(forcebench), against an installation or a build
// folder); the program reads that package's models and presets wherever it was moved, and
// fb::DataPath(fb::Data::kSuites) is its shipped suites' folder. Different runs may be prepared
// and simulated on different threads at once. Units: SI, as the keys say
// (docs/design/conventions.md); every error a user can cause is an fb::InputError whose message
// names the file and the JSON pointer.
#pragma once

#include "control/plugin_loader.h"  // LoadPlugins: controllers from plugins (.so)
#include "core/data_paths.h"        // DataPath: the package's models, presets, suites, scripts
#include "core/errors.h"            // InputError, exit codes
#include "runner/run.h"             // Prepare, Simulate, WriteResult, RunResult
#include "runner/schema.h"          // LoadScenarioFile, LoadScenarioJson with the shipped schema
#include "scenario/scenario.h"      // Scenario, Override, ParseOverride
