// forcebench tune TUNE : choose DAHI parameters by optimisation over the training runs of a
// tune file, report start and result on its validation runs, write the result as a preset
// file. The logic is in src/tune/.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/commands.h"
#include "cli/file_kind.h"
#include "core/errors.h"
#include "core/stop_signal.h"
#include "record/result_folder.h"
#include "scenario/json_strict.h"
#include "sweep/pool.h"
#include "tune/tune.h"

namespace fb {
namespace {

struct TuneArgs {
  std::string file;
  std::string out = "results";
  std::string preset;
  int jobs = 1;
  bool quiet = false;
  bool reference = false;
  bool dry_run = false;
};

std::string Values(const TuneSpec& s, const std::vector<double>& x) {
  std::string t;
  for (size_t i = 0; i < x.size(); ++i) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%s%s = %.6g", i ? ", " : "", s.parameters[i].name.c_str(),
                  x[i]);
    t += buf;
  }
  return t;
}

int DoTune(const TuneArgs& a) {
  if (a.reference) {
    PrintTuneReference(stdout);
    return kExitOk;
  }
  if (a.file.empty()) throw InputError("tune: give a tune file");
  // SIGINT / SIGTERM: the running runs stop at their next tick boundary, no further batch
  // starts and nothing final is written; a second signal kills the workers at once. The same
  // command again reuses every finished run. Installed before loading, so that a signal during
  // the set-up still gives the one line.
  InstallStopHandlers(&KillPoolWorkers);
  const nlohmann::json doc = LoadStrictJsonFile(a.file);
  ExpectKind(a.file, doc, FileKind::kTune);
  const TuneSpec spec = LoadTuneJson(doc, a.file);
  if (!a.preset.empty() && std::filesystem::is_directory(a.preset))
    throw InputError("--write-preset: " + a.preset + " is a folder; give the preset file's path");
  TuneOptions opt;
  opt.out = a.out;
  opt.jobs = a.jobs;
  opt.quiet = a.quiet;
  opt.check_only = a.dry_run;
  opt.stop = &StopRequested();
  const TuneOutcome o = RunTune(spec, opt);
  if (a.dry_run) {
    std::printf(
        "%s: %d training and %d validation runs, %zu parameters (%s), %s, at most %d "
        "evaluations x %d starts; every run and the start and both corners of the bounds "
        "validated\n",
        a.file.c_str(), o.training_runs, o.validation_runs, spec.parameters.size(),
        Values(spec, o.start).c_str(), spec.algorithm.c_str(), spec.max_evaluations, spec.starts);
    return kExitOk;
  }
  if (o.stopped) {
    std::fprintf(stderr,
                 "forcebench: tune %s interrupted by %s after %d evaluations: no tune.json and no "
                 "preset written; run the same command again (finished runs are reused)\n",
                 spec.name.c_str(), StopSignalName(), o.evaluations);
    return 128 + (StopSignalNumber() != 0 ? StopSignalNumber() : SIGINT);
  }
  if (!a.preset.empty()) {
    std::ifstream in(o.folder + "/preset.json", std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    WriteFileAtomic(a.preset, text);
  }
  if (!a.quiet) {
    std::printf("%-12s %-52s %12s %12s\n", "", "parameters", "training J", "validation J");
    auto row = [&](const char* what, const std::vector<double>& x, const TuneSetResult& t,
                   const TuneSetResult& v) {
      char vj[32] = "-";
      if (o.has_validation) std::snprintf(vj, sizeof(vj), "%.6g", v.objective);
      std::printf("%-12s %-52s %12.6g %12s\n", what, Values(spec, x).c_str(), t.objective, vj);
    };
    row("start", o.start, o.train_start, o.valid_start);
    row("result", o.best, o.train_best, o.valid_best);
    std::printf("%d evaluations in %d batches, %.1f s wall at -j %d\n", o.evaluations, o.batches,
                o.wall_s, a.jobs);
    std::printf("tune.json: %s/tune.json\npreset: %s\n", o.folder.c_str(),
                a.preset.empty() ? (o.folder + "/preset.json").c_str() : a.preset.c_str());
  }
  return kExitOk;
}

}  // namespace

void AddTuneCommand(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<TuneArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tune",
      "Choose DAHI parameters (alpha, beta, U, sigma_max) by derivative-free optimisation "
      "(NLopt) over the training runs of TUNE, evaluating each batch of candidates on -j "
      "worker processes; report start and result on the validation runs; write OUT/<name>/ "
      "(evaluations.csv, tune.json, preset.json)");
  cmd->add_option("TUNE", a->file, "a tune file (forcebench tune --reference lists its keys)")
      ->type_name("");
  AddPresetsOption(cmd);
  AddPluginOption(cmd);
  cmd->add_option("-j,--jobs", a->jobs, "worker processes")->type_name("N")->capture_default_str();
  cmd->add_option("-o,--out", a->out, "folder that receives <name>/")
      ->type_name("DIR")
      ->capture_default_str();
  cmd->add_option("--write-preset", a->preset, "also write the resulting preset file to this path")
      ->type_name("FILE");
  cmd->add_flag("--dry-run", a->dry_run,
                "check the tune file, its runs and its bounds; run nothing");
  cmd->add_flag("--reference", a->reference, "print the tune-file reference (Markdown)");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress lines and no table");
  cmd->callback([a, exit_code] { *exit_code = DoTune(*a); });
}

}  // namespace fb
