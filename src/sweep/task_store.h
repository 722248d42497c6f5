// The sweep folder, shared by every backend:
//   OUT/<sweep>/sweep.json       the sweep file as loaded, with its source path
//   OUT/<sweep>/tasks.jsonl      one task per line (index, id, name, axes, resolved scenario)
//   OUT/<sweep>/runs/<task>/     one result folder per task, plus task.json (id and binary)
//                                written before the run and failure.json when it crashed
//   OUT/<sweep>/logs/            worker output; slurm/ the batch scripts and their logs
// A task is complete when its metrics.json exists and task.json names its id and binary.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "sweep/expand.h"
#include "sweep/sweep_file.h"

namespace fb {

struct SweepFolder {
  std::string root;  // OUT/<sweep>
  std::string Runs() const { return root + "/runs"; }
  std::string TaskDir(const SweepTask& t) const { return Runs() + "/" + t.name; }
  std::string Path(const std::string& file) const { return root + "/" + file; }
};

// Writes sweep.json and tasks.jsonl (atomically). Throws InputError when it cannot.
void WriteTaskList(const SweepFolder& f, const SweepSpec& spec,
                   const std::vector<SweepTask>& tasks);
// Reads them back. Throws InputError naming the folder when they are missing or damaged.
SweepSpec ReadSweepSpec(const SweepFolder& f);
std::vector<SweepTask> ReadTaskList(const SweepFolder& f);
// Only line `index` of tasks.jsonl (a worker needs one task, not the whole list).
SweepTask ReadTask(const SweepFolder& f, int index);

// Fnv1a64Words of this executable's file, hashed once per process: a result made by another
// binary is not reused.
const std::string& BinaryFingerprint();

bool TaskComplete(const SweepFolder& f, const SweepTask& t, const std::string& binary);

// RunTaskHere's return when stop interrupted the task: nothing of it was written but task.json
// (and frames so far), so the task is not complete and a rerun of the sweep runs it again.
constexpr int kTaskInterrupted = 130;

// Runs one task in this process: result folder, task.json, simulation, metrics.json last.
// A scenario that cannot be prepared is recorded as outcome "error" (failure.json). Returns
// 0 when a result or a failure record was written, kTaskInterrupted when stop became true
// before the simulation ended.
int RunTaskHere(const SweepFolder& f, const SweepTask& t, const std::atomic<bool>* stop = nullptr);

// Records a task that produced no result (outcome "crashed" or "error") in failure.json.
void RecordTaskFailure(const SweepFolder& f, const SweepTask& t, const std::string& outcome,
                       const std::string& reason);

// "worker killed by signal 11 (Segmentation fault)" / "worker exited with status 3"; the same
// text for a wait status (local pool) and a shell's $? (Slurm element).
std::string CrashReason(bool signaled, int code);

}  // namespace fb
