#include "sweep/task_store.h"

#include <fnmatch.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "control/plugin_loader.h"
#include "core/errors.h"
#include "core/file_text.h"
#include "record/result_folder.h"
#include "runner/run.h"
#include "runner/schema.h"
#include "scenario/json_strict.h"
#include "sweep/hash.h"

namespace fb {
namespace {

using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

ordered_json TaskLine(const SweepTask& t) {
  ordered_json j;
  j["index"] = t.index;
  j["id"] = t.id;
  j["name"] = t.name;
  j["base"] = t.base;
  j["replicate"] = t.replicate;
  j["axes"] = t.axes;
  j["scenario"] = t.scenario;
  return j;
}

SweepTask TaskFrom(const std::string& line, const std::string& where) {
  try {
    const ordered_json j = ordered_json::parse(line);
    SweepTask t;
    t.index = j.at("index").get<int>();
    t.id = j.at("id").get<std::string>();
    t.name = j.at("name").get<std::string>();
    t.base = j.at("base").get<std::string>();
    t.replicate = j.at("replicate").get<int>();
    t.axes = j.at("axes");
    t.scenario = j.at("scenario");
    return t;
  } catch (const std::exception& e) {
    throw InputError(where + ": damaged task line (" + e.what() + ")");
  }
}

// Test hook for task isolation: FORCEBENCH_SWEEP_FAULT=abort:PATTERN makes a worker abort
// (as a crash would) on the tasks whose names match the shell pattern.
void MaybeInjectFault(const std::string& name) {
  const char* f = std::getenv("FORCEBENCH_SWEEP_FAULT");
  if (f == nullptr || std::strncmp(f, "abort:", 6) != 0) return;
  if (fnmatch(f + 6, name.c_str(), 0) == 0) std::abort();
}

}  // namespace

void WriteTaskList(const SweepFolder& f, const SweepSpec& spec,
                   const std::vector<SweepTask>& tasks) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(f.Runs(), ec);
  fs::create_directories(f.Path("logs"), ec);
  if (ec) throw InputError(f.root + ": cannot create the sweep folder: " + ec.message());
  ordered_json s;
  s["source"] = fs::absolute(spec.source).lexically_normal().string();
  s["sweep"] = spec.doc;
  WriteFileAtomic(f.Path("sweep.json"), s.dump(2) + "\n");
  std::string lines;
  for (const SweepTask& t : tasks) lines += TaskLine(t).dump() + "\n";
  WriteFileAtomic(f.Path("tasks.jsonl"), lines);
}

SweepSpec ReadSweepSpec(const SweepFolder& f) {
  const std::string text = FileText(f.Path("sweep.json"));
  if (text.empty())
    throw InputError(f.root + ": not a sweep folder (no sweep.json); expand a sweep file first");
  const json j = ParseStrictJson(text, f.Path("sweep.json"));
  if (!j.contains("source") || !j.contains("sweep"))
    throw InputError(f.Path("sweep.json") + ": expected keys source and sweep");
  return LoadSweepJson(j["sweep"], j["source"].get<std::string>());
}

std::vector<SweepTask> ReadTaskList(const SweepFolder& f) {
  std::ifstream in(f.Path("tasks.jsonl"));
  if (!in) throw InputError(f.root + ": not a sweep folder (no tasks.jsonl)");
  std::vector<SweepTask> out;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty())
      out.push_back(TaskFrom(line, f.Path("tasks.jsonl") + ":" + std::to_string(out.size() + 1)));
  return out;
}

SweepTask ReadTask(const SweepFolder& f, int index) {
  std::ifstream in(f.Path("tasks.jsonl"));
  if (!in) throw InputError(f.root + ": not a sweep folder (no tasks.jsonl)");
  std::string line;
  for (int i = 0; std::getline(in, line); ++i)
    if (i == index) return TaskFrom(line, f.Path("tasks.jsonl") + ":" + std::to_string(i + 1));
  throw InputError(f.root + ": task index " + std::to_string(index) + " is beyond the task list");
}

const std::string& BinaryFingerprint() {
  // The binary and the plugins it has loaded (loaded before any command runs): a rebuilt
  // plugin makes the tasks run again, as a rebuilt binary does.
  static const std::string fp = [] {
    std::string bytes = FileText("/proc/self/exe");
    for (const std::string& p : LoadedPlugins()) bytes += p + "\n" + FileText(p);
    return HexId(Fnv1a64Words(bytes));
  }();
  return fp;
}

bool TaskComplete(const SweepFolder& f, const SweepTask& t, const std::string& binary) {
  namespace fs = std::filesystem;
  const std::string dir = f.TaskDir(t);
  if (!fs::exists(dir + "/metrics.json")) return false;
  try {
    const json j = json::parse(FileText(dir + "/task.json"));
    return j.at("id") == t.id && (binary.empty() || j.at("binary") == binary);
  } catch (const std::exception&) {
    return false;
  }
}

void RecordTaskFailure(const SweepFolder& f, const SweepTask& t, const std::string& outcome,
                       const std::string& reason) {
  ResultFolder folder(f.TaskDir(t));
  ordered_json j;
  j["id"] = t.id;
  j["outcome"] = outcome;
  j["reason"] = reason;
  folder.Write("failure.json", j.dump(2) + "\n");
}

int RunTaskHere(const SweepFolder& f, const SweepTask& t, const std::atomic<bool>* stop) {
  namespace fs = std::filesystem;
  {
    // Holds the folder's lock only while marking it: WriteResult takes it again.
    const ResultFolder folder(f.TaskDir(t));  // removes a stale metrics.json
    std::error_code ec;
    fs::remove(folder.Path("failure.json"), ec);
    ordered_json marker;
    marker["id"] = t.id;
    marker["binary"] = BinaryFingerprint();
    folder.Write("task.json", marker.dump(2) + "\n");
  }
  try {
    const std::vector<Scenario> s =
        LoadScenarioJson(json::parse(t.scenario.dump()), "task " + t.name);
    PreparedRun p = Prepare(s.at(0));
    MaybeInjectFault(t.name);
    RunOptions opt;
    opt.out_dir = f.Runs();
    opt.stop = stop;
    RunResult r = Simulate(p, opt);
    if (r.outcome == Outcome::kInterrupted) return kTaskInterrupted;
    WriteResult(s.at(0), r, f.Runs());
  } catch (const InputError& e) {
    RecordTaskFailure(f, t, "error", e.what());
  }
  return 0;
}

std::string CrashReason(bool signaled, int code) {
  if (signaled)
    return "worker killed by signal " + std::to_string(code) + " (" + strsignal(code) + ")";
  return "worker exited with status " + std::to_string(code);
}

}  // namespace fb
