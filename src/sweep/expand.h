// Expansion of a sweep into its task list, before anything runs: every task is a
// fully resolved, validated scenario with a content-derived id and a readable name.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/run.h"
#include "scenario/scenario.h"
#include "sweep/sweep_file.h"

namespace fb {

struct SweepTask {
  int index = 0;                // position in the task list (array element, line of tasks.jsonl)
  std::string id;               // 16 hex digits: FNV-1a 64 of the resolved scenario's JSON text
  std::string name;             // base run + axis values (+ replicate); also the scenario's name
  std::string base;             // the base run's name
  int replicate = 0;            // 0 .. replicates-1
  nlohmann::ordered_json axes;  // axis name -> value of this point
  nlohmann::ordered_json scenario;  // the resolved scenario (loads again as a scenario)
};

// The points of one axis for grid and zip mode (values, range points or `count` draws).
std::vector<nlohmann::json> AxisPoints(const Axis& a);

// Expands and validates. Throws InputError naming the sweep file and, for a point that does
// not fit, the axis, the point and the scenario's own message (key, value, allowed range); an
// empty sweep, or one of more than max_tasks tasks, is refused.
std::vector<SweepTask> ExpandSweep(const SweepSpec& spec, int max_tasks = kDefaultMaxTasks);

// Builds every task's plant once (Prepare: model files, the arm's reach, frame settings), so
// a task that cannot run is refused before the first one runs. Throws InputError naming it.
// Returns what each task needs (in task order), for the checks of the output folders.
std::vector<RunEstimate> PrepareEveryTask(const SweepSpec& spec,
                                          const std::vector<SweepTask>& tasks);

// Task ids are FNV-1a 64 of this text.
std::string TaskIdOf(const nlohmann::ordered_json& resolved_scenario);

}  // namespace fb
