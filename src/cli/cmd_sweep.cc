// forcebench sweep SWEEP : expand a sweep file into tasks and run them on a local pool of
// worker processes or as a Slurm job array; summarise. The logic is in src/sweep/.
#include <unistd.h>

#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/file_kind.h"
#include "core/data_paths.h"
#include "core/errors.h"
#include "core/stop_signal.h"
#include "record/output_check.h"
#include "scenario/json_strict.h"
#include "sweep/expand.h"
#include "sweep/pool.h"
#include "sweep/slurm.h"
#include "sweep/summary.h"
#include "sweep/task_store.h"

namespace fb {
namespace {

struct SweepArgs {
  std::string target;
  std::string out = "results";
  int jobs = 1;
  int max_tasks = kDefaultMaxTasks;
  std::string backend = "local";
  bool dry_run = false;
  bool no_run = false;
  bool force = false;
  bool no_submit = false;
  bool collect = false;
  bool reference = false;
  bool quiet = false;
  bool plot = false;
  int run_task = -1;
  int record_crash = -1;
  int exit_status = 0;
  SlurmOptions slurm;
};

std::string SelfPath() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw InputError("cannot find the forcebench executable (/proc/self/exe)");
  return std::string(buf, static_cast<size_t>(n));
}

// The sweep's figure, by plot_sweep.py of the installation or source tree this binary belongs
// to (core/data_paths.h), with Debian's matplotlib.
void Plot(const SweepFolder& f, bool quiet) {
  const std::string scripts = DataPath(Data::kScripts);
  if (scripts.empty()) {
    std::fprintf(stderr, "forcebench: no figure: %s\n", DataNotFound(Data::kScripts).c_str());
    return;
  }
  const std::string script = scripts + "/plot_sweep.py";
  if (!std::filesystem::exists(script) || !std::filesystem::exists("/usr/bin/python3")) {
    std::fprintf(stderr, "forcebench: no figure: needs /usr/bin/python3 and %s\n", script.c_str());
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + f.root + "' '" +
                          f.Path("figure.png") + "'" + (quiet ? " >/dev/null" : "");
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "forcebench: the figure could not be drawn (%s)\n", cmd.c_str());
}

// Exit 1 when a task ended in an outcome the sweep file does not declare a result
// (/expected_outcomes); the summary counts every outcome either way.
int Summarise(const SweepFolder& f, const SweepSpec& spec, const std::vector<SweepTask>& tasks,
              bool quiet) {
  const std::vector<SummaryRowData> rows = CollectRows(f, spec, tasks);
  WriteSummary(f, spec, rows);
  if (!quiet) {
    PrintBestAndFront(spec, rows, stdout);
    std::printf("\nsummary: %s\n", f.Path("summary.csv").c_str());
  }
  int expected = 0, failed = 0;
  for (const SummaryRowData& r : rows) {
    if (r.outcome == "completed") continue;
    (IsExpectedOutcome(spec, r.outcome) ? expected : failed) += 1;
  }
  if (expected > 0 && failed == 0 && !quiet) {
    std::string names;
    for (const std::string& o : spec.expected_outcomes) names += (names.empty() ? "" : ", ") + o;
    std::printf(
        "%d of %zu tasks ended in an outcome the sweep declares a result "
        "(expected_outcomes: %s)\n",
        expected, rows.size(), names.c_str());
  }
  return failed == 0 ? kExitOk : kExitRunFailed;
}

// A sweep folder: one task (a worker), a crash record, or the summary.
int DoFolder(const SweepArgs& a) {
  const SweepFolder f{a.target};
  if (a.run_task >= 0) {
    const SweepTask t = ReadTask(f, a.run_task);
    if (!a.force && TaskComplete(f, t, BinaryFingerprint())) return kExitOk;
    InstallStopHandlers();
    if (RunTaskHere(f, t, &StopRequested()) == kTaskInterrupted) {
      std::fprintf(stderr,
                   "forcebench: interrupted by %s during task %s; nothing of it was written, "
                   "run it again to complete it\n",
                   StopSignalName(), t.name.c_str());
      return 128 + StopSignalNumber();
    }
    return kExitOk;
  }
  if (a.record_crash >= 0) {
    const SweepTask t = ReadTask(f, a.record_crash);
    const bool signaled = a.exit_status > 128;
    RecordTaskFailure(f, t, "crashed",
                      CrashReason(signaled, signaled ? a.exit_status - 128 : a.exit_status));
    return kExitOk;
  }
  if (a.collect) {
    const int rc = Summarise(f, ReadSweepSpec(f), ReadTaskList(f), a.quiet);
    if (a.plot) Plot(f, a.quiet);
    return rc;
  }
  throw InputError(a.target +
                   ": a sweep folder takes --collect (or --run-task I); to run the sweep, "
                   "give its sweep file");
}

// Before anything is written: the sweep folder and every task's result folder can be created
// and written, and the file system has room for the tasks that will run.
void CheckSweepOutputs(const SweepSpec& spec, const SweepFolder& f,
                       const std::vector<SweepTask>& tasks, const std::vector<RunEstimate>& needs,
                       bool force) {
  const std::string owner = "sweep " + spec.name;
  std::vector<PlannedOutput> outs = {
      {f.root, owner, 0, ""}, {f.Runs(), owner, 0, ""}, {f.Path("logs"), owner, 0, ""}};
  std::vector<PlannedOutput> to_run;
  for (size_t i = 0; i < tasks.size(); ++i) {
    const RunEstimate& e = needs[i];
    PlannedOutput o{f.TaskDir(tasks[i]), "task " + tasks[i].name, e.DiskBytes(e.scenario_frames),
                    e.DiskDetail(e.scenario_frames)};
    outs.push_back(o);
    if (force || !TaskComplete(f, tasks[i], BinaryFingerprint())) to_run.push_back(o);
  }
  CheckOutputFolders(outs);
  CheckFreeSpace(to_run);
}

int DoSweep(const SweepArgs& a) {
  if (a.reference) {
    PrintSweepReference(stdout);
    return kExitOk;
  }
  if (a.target.empty()) throw InputError("sweep: give a sweep file (or a sweep folder)");
  if (std::filesystem::is_directory(a.target)) return DoFolder(a);
  if (a.collect || a.run_task >= 0 || a.record_crash >= 0)
    throw InputError(a.target + ": --collect and --run-task take a sweep folder");
  if (a.jobs < 1) throw InputError("-j: expected at least 1 worker, got " + std::to_string(a.jobs));
  if (a.backend != "local" && a.backend != "slurm")
    throw InputError("--backend: \"" + a.backend + "\" is not one of: local, slurm");

  const nlohmann::json doc = LoadStrictJsonFile(a.target);
  ExpectKind(a.target, doc, FileKind::kSweep);
  const SweepSpec spec = LoadSweepJson(doc, a.target);
  const std::vector<SweepTask> tasks = ExpandSweep(spec, a.max_tasks);
  const std::vector<RunEstimate> needs = PrepareEveryTask(spec, tasks);
  if (a.dry_run) {
    for (const SweepTask& t : tasks)
      std::printf("%5d  %s  %s  %s\n", t.index, t.id.c_str(), t.name.c_str(),
                  t.axes.dump().c_str());
    std::printf("%zu tasks, every one validated\n", tasks.size());
    return kExitOk;
  }
  if (a.out.empty()) throw InputError("--out: the output folder name is empty (default: results)");
  const SweepFolder f{a.out + "/" + spec.name};
  CheckSweepOutputs(spec, f, tasks, needs, a.force);
  WriteTaskList(f, spec, tasks);
  if (a.no_run) {
    std::printf("%zu tasks: %s\n", tasks.size(), f.Path("tasks.jsonl").c_str());
    return kExitOk;
  }
  if (a.backend == "slurm") {
    SlurmOptions opt = a.slurm;
    opt.exe = SelfPath();
    const SlurmScripts s = WriteSlurmScripts(f, static_cast<int>(tasks.size()), opt);
    std::printf("%zu tasks; scripts %s and %s\n", tasks.size(), s.array.c_str(), s.collect.c_str());
    if (a.no_submit) return kExitOk;
    const SlurmJobs j = SubmitSlurm(s);
    std::printf(
        "submitted array job %s and collect job %s (afterany); the summary appears "
        "in %s\n",
        j.array_job.c_str(), j.collect_job.c_str(), f.Path("summary.csv").c_str());
    return kExitOk;
  }
  PoolOptions po;
  po.jobs = a.jobs;
  po.force = a.force;
  po.quiet = a.quiet;
  po.progress = isatty(fileno(stderr)) != 0;
  // SIGINT / SIGTERM: the running tasks stop at their next tick boundary and write nothing, no
  // further task starts, no summary is written; a second signal kills the workers and ends
  // the sweep at once. Running the same command again completes the sweep.
  InstallStopHandlers(&KillPoolWorkers);
  po.stop = &StopRequested();
  const PoolReport rep = RunLocalPool(f, tasks, po);
  if (rep.stopped) {
    std::fprintf(stderr,
                 "forcebench: sweep %s interrupted by %s: %d of %d tasks have a result, %d "
                 "interrupted and %d not started (nothing of them written), no "
                 "summary; run the same command again to complete it\n",
                 spec.name.c_str(), StopSignalName(), rep.skipped + rep.ran, rep.total,
                 rep.interrupted, rep.not_started);
    return 128 + (StopSignalNumber() != 0 ? StopSignalNumber() : SIGINT);
  }
  if (!a.quiet)
    std::printf("%d tasks: %d run, %d reused, %d not completed; %.1f s wall at -j %d\n", rep.total,
                rep.ran, rep.skipped, rep.failed, rep.wall_s, a.jobs);
  const int rc = Summarise(f, spec, tasks, a.quiet);
  if (a.plot) Plot(f, a.quiet);
  return rc;
}

}  // namespace

void AddSweepCommand(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a batch sweep: expand SWEEP into tasks, run them (-j N local workers or a Slurm "
      "array) into OUT/<sweep>/, write summary.csv, summary.json and pareto.csv. Exit 1 when "
      "a task did not complete (or ended in an outcome its expected_outcomes do not name)");
  cmd->add_option("SWEEP", a->target, "a sweep file, or a sweep folder (with --collect)")
      ->type_name("");
  AddPresetsOption(cmd);
  AddPluginOption(cmd);
  cmd->add_option("-j,--jobs", a->jobs, "worker processes of the local backend")
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("-o,--out", a->out, "folder that receives <sweep>/")
      ->type_name("DIR")
      ->capture_default_str();
  cmd->add_option("--backend", a->backend, "local or slurm")
      ->type_name("NAME")
      ->capture_default_str();
  cmd->add_option("--max-tasks", a->max_tasks, "refuse sweeps of more tasks than this")
      ->type_name("N")
      ->capture_default_str();
  cmd->add_flag("--dry-run", a->dry_run, "expand and validate, print the task list, run nothing");
  cmd->add_flag("--no-run", a->no_run,
                "write the sweep folder and tasks.jsonl, run nothing (for xargs or parallel)");
  cmd->add_flag("--force", a->force, "rerun tasks that already have a complete result");
  cmd->add_flag("--collect", a->collect,
                "with a sweep folder: rebuild the summary from whatever has finished");
  cmd->add_flag("--no-submit", a->no_submit, "slurm: write the scripts, do not submit them");
  cmd->add_option("--slurm-limit", a->slurm.limit,
                  "slurm: array elements running at once (0 = no limit)")
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--slurm-time", a->slurm.time, "slurm: time limit per task")
      ->type_name("TIME")
      ->capture_default_str();
  cmd->add_option("--slurm-mem", a->slurm.mem, "slurm: memory per task")
      ->type_name("SIZE")
      ->capture_default_str();
  cmd->add_option("--slurm-partition", a->slurm.partition, "slurm: partition")->type_name("NAME");
  cmd->add_flag("--reference", a->reference, "print the sweep-file reference (Markdown)");
  cmd->add_flag("-q,--quiet", a->quiet, "print nothing but errors");
  cmd->add_flag("--plot", a->plot,
                "also draw <sweep>/figure.png with scripts/plot_sweep.py (heat map, curves or "
                "box plots)");
  cmd->add_option("--run-task", a->run_task, "with a sweep folder: run task I here (a worker)")
      ->type_name("I");
  cmd->add_option("--record-crash", a->record_crash, "")->group("");
  cmd->add_option("--exit-status", a->exit_status, "")->group("");
  cmd->callback([a, exit_code] { *exit_code = DoSweep(*a); });
}

}  // namespace fb
