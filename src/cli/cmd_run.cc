// forcebench run SCENARIO... : simulate, write results/<run>/ and results/summary.csv, print a
// summary table.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/summary.h"
#include "core/errors.h"
#include "core/stop_signal.h"
#include "core/throttle.h"
#include "record/output_check.h"
#include "record/outputs.h"
#include "record/renderer.h"
#include "record/result_folder.h"
#include "runner/run.h"

namespace fb {
namespace {

// The summary of the invocation's runs, beside their folders.
constexpr const char* kSummaryFile = "summary.csv";

struct RunArgs {
  std::vector<std::string> scenarios;
  std::vector<std::string> sets;
  std::vector<std::string> only;
  std::string out = "results";
  bool frames = false;
  bool video = false;
  bool no_key_frames = false;
  bool quiet = false;
};

// Before the first run: every result folder can be created and written, and the file system
// has room for the estimated series and frames of all of them.
void CheckOutputs(const RunArgs& a, const std::vector<PreparedRun>& prepared) {
  std::vector<PlannedOutput> outs;
  for (const PreparedRun& p : prepared) {
    const Scenario& s = p.scenario();
    if (s.name == kSummaryFile)
      throw InputError(s.source + ": /name: a run named " + kSummaryFile +
                       " would take the place of the summary file in " + a.out +
                       "; give it another name");
    const bool frames = a.frames || a.video || p.estimate().scenario_frames;
    outs.push_back({a.out + "/" + s.name, "run " + s.name, p.estimate().DiskBytes(frames),
                    p.estimate().DiskDetail(frames)});
  }
  CheckOutputFolders(outs);
  CheckFreeSpace(outs);
}

int DoRun(const RunArgs& a) {
  // An empty --out would put the run folders at the file-system root.
  if (a.out.empty()) throw InputError("--out: the output folder name is empty (default: results)");
  // SIGINT / SIGTERM: the first stops the running simulation at the next tick boundary (one
  // that comes while the runs are prepared stops the first run before its first tick); a
  // second ends the process at once.
  InstallStopHandlers();
  // Everything is loaded and validated before the first run: bad input writes nothing.
  const std::vector<Scenario> all = LoadAll(a.scenarios, a.sets, a.only, a.quiet);
  std::vector<PreparedRun> prepared = PrepareAll(all);
  CheckOutputs(a, prepared);
  // A build without rendering (or without its module) says so once, not once a run. Only a
  // run that renders opens the module.
  bool key_frames = false;
  for (const PreparedRun& p : prepared)
    key_frames = key_frames || p.scenario().outputs.As<OutputParams>().key_frames;
  if (key_frames && !a.no_key_frames && !a.quiet && !RenderingAvailable())
    std::fprintf(stderr, "forcebench: %s: no key frames are written\n",
                 RenderingUnavailableReason().c_str());
  const bool tty = isatty(fileno(stderr));
  std::vector<SummaryRow> rows;
  int rc = kExitOk;
  for (size_t i = 0; i < all.size(); ++i) {
    const Scenario& s = all[i];
    RunOptions opt;
    opt.out_dir = a.out;
    opt.frames = a.frames;
    opt.video = a.video;
    opt.key_frames = !a.no_key_frames;
    opt.stop = &StopRequested();
    // After the first run's set-up (which may still refuse it, in one line), before its first
    // tick: the runs too short for a stability verdict.
    if (i == 0) opt.before_first_tick = [&all] { WarnShortTracking(all); };
    // The progress line redraws at most ten times a second, however fast the run goes.
    Throttle redraw(0.1);
    const auto t0 = std::chrono::steady_clock::now();
    if (tty && !a.quiet) {
      opt.progress = [&](Tick k, Tick n) {
        const double now =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!redraw.Due(now)) return;
        std::fprintf(stderr, "\r[%zu/%zu] %-40s %3d%%", i + 1, all.size(), s.name.c_str(),
                     static_cast<int>(100 * k / std::max<Tick>(n, 1)));
        std::fflush(stderr);
      };
    }
    RunResult r = Simulate(prepared[i], opt);
    if (tty && !a.quiet) std::fprintf(stderr, "\r\033[K");
    if (r.outcome == Outcome::kInterrupted || StopRequested().load()) {
      // Nothing of an interrupted run is written: its folder holds no metrics.json from it.
      const int sig = StopSignalNumber() != 0 ? StopSignalNumber() : SIGINT;
      std::fprintf(stderr,
                   "forcebench: interrupted by %s during run %s (%s); its results were not "
                   "written, %zu later run(s) skipped\n",
                   StopSignalName(), s.name.c_str(), r.reason.c_str(), all.size() - i - 1);
      return 128 + sig;
    }
    WriteResult(s, r, a.out);
    if (!a.quiet)
      std::fprintf(stderr, "[%zu/%zu] %s: %s (%.2f s wall) -> %s\n", i + 1, all.size(),
                   s.name.c_str(), OutcomeName(r.outcome), r.timing.wall_time_s, r.dir.c_str());
    for (const std::string& note : r.notes)
      std::fprintf(stderr, "forcebench: %s: %s\n", s.name.c_str(), note.c_str());
    if (r.outcome != Outcome::kCompleted) {
      std::fprintf(stderr, "forcebench: run %s %s: %s\n", s.name.c_str(), OutcomeName(r.outcome),
                   r.reason.c_str());
      rc = kExitRunFailed;
    }
    // A completed run that does not settle is a result, not a failure (exit 0), but never a
    // quiet one: one line on stderr, even with --quiet.
    if (r.outcome == Outcome::kCompleted && r.stability.verdict != Verdict::kSettled)
      std::fprintf(stderr, "forcebench: run %s is %s: %s\n", s.name.c_str(),
                   VerdictName(r.stability.verdict), r.stability.reason.c_str());
    rows.push_back(SummaryRowFrom(s, r.metrics));
  }
  WriteFileAtomic(a.out + "/" + kSummaryFile, SummaryCsv(rows));
  PrintSummary(rows, stdout);
  return rc;
}

}  // namespace

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run scenarios; write OUT/<run>/ for each and OUT/summary.csv, print a summary table");
  cmd->add_option("SCENARIO", args->scenarios,
                  "scenario files or folders of them (a folder's other files are skipped)")
      ->type_name("")
      ->required();
  AddPresetsOption(cmd);
  AddPluginOption(cmd);
  cmd->add_option("--set", args->sets,
                  "override a value: /json/pointer=VALUE (JSON, or a bare string); repeatable")
      ->type_name("POINTER=VALUE");
  cmd->add_option("--only", args->only,
                  "run only the runs whose names match this shell pattern; repeatable")
      ->type_name("PATTERN");
  cmd->add_option("-o,--out", args->out,
                  "folder that receives one sub-folder per run and summary.csv")
      ->type_name("DIR")
      ->capture_default_str();
  cmd->add_flag("--frames", args->frames, "write rendered PNG frames into <run>/frames/");
  cmd->add_flag("--video", args->video,
                "also assemble the frames into <run>/video.mp4 (needs ffmpeg on PATH)");
  cmd->add_flag("--no-key-frames", args->no_key_frames,
                "do not render the key frames (key_frames/, contact_sheet.png) of each run");
  cmd->add_flag("-q,--quiet", args->quiet, "print only the summary table (and warnings)");
  cmd->callback([args, exit_code] { *exit_code = DoRun(*args); });
}

}  // namespace fb
