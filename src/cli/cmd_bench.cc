// forcebench bench [SCENARIO...] : the harness against MuJoCo alone (runner/bench.h).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "core/data_paths.h"
#include "core/errors.h"
#include "core/patterns.h"
#include "core/spawn.h"
#include "core/text.h"
#include "record/result_folder.h"
#include "runner/bench.h"

namespace fb {
namespace {

// One of each plant, from the shipped suites: the slider on the plane, the arm on the sine
// plate, the arm on the clamped tape (shortened as scenarios/tune/ shortens it: contact 0-10 s,
// tracking 10-22 s).
struct DefaultRun {
  const char* file;  // in the shipped suites' folder
  const char* run;
  std::vector<std::string> sets;
};
const std::vector<DefaultRun>& Defaults() {
  static const std::vector<DefaultRun> kDefaults = {
      {"paper-sim/plane.json", "sim-slider-plane-dahi-exp", {}},
      {"arm-sim/sine.json", "sim-arm-sine-dahi-exp", {}},
      {"paper-exp/clamped.json",
       "exp-clamped-dahi-exp",
       {"/task/duration_s=22", "/task/tracking_start_s=10"}},
  };
  return kDefaults;
}

struct Job {
  Scenario scenario;
  std::vector<std::string> sets;  // what loaded it, for the RSS run
};

std::string DurationSet(double s) { return "/task/duration_s=" + NumberText(s, 17); }

// Peak RSS [MB] of `forcebench run` of this one run without key frames, in a process of its
// own; -1 (and a note on stderr) when it cannot be measured.
double PeakRssMb(const Job& job) {
  namespace fs = std::filesystem;
  char tmpl[] = "/tmp/forcebench-bench-XXXXXX";
  if (!mkdtemp(tmpl)) return -1.0;
  const std::string out = tmpl;
  std::vector<std::string> args = {
      "/proc/self/exe", "run", job.scenario.source, "--only", job.scenario.name, "--out", out, "-q",
      "--no-key-frames"};
  for (const std::string& s : job.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  // ru_maxrss of the child is in KiB; reported in MB.
  const ChildResult child = SpawnAndWait("/proc/self/exe", args);
  const double mb = child.Succeeded() ? child.usage.ru_maxrss * 1024.0 / 1e6 : -1.0;
  std::error_code ec;
  fs::remove_all(out, ec);
  if (mb < 0)
    std::fprintf(stderr, "forcebench bench: %s: the peak RSS run did not complete\n",
                 job.scenario.name.c_str());
  return mb;
}

// --json PATH must be writable before minutes of benchmarking, not after.
void CheckJsonPath(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("--json " + path + ": is a folder, not a file");
  const fs::path parent = fs::path(path).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  if (!fs::is_directory(dir, ec))
    throw InputError("--json " + path + ": the folder " + dir + " does not exist");
  if (access(dir.c_str(), W_OK) != 0)
    throw InputError("--json " + path + ": the folder " + dir + " is not writable");
}

}  // namespace

void AddBenchCommand(CLI::App& app, int* exit_code) {
  struct Args {
    std::vector<std::string> scenarios, sets, only;
    int rounds = 5;
    double duration_s = 0.0;
    std::string json;
    bool no_rss = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Time the harness against a raw mj_step loop on the same model and commands; print the "
      "ratio, steps per second, real-time factor and peak RSS");
  cmd->add_option("SCENARIO", args->scenarios,
                  "scenario files or folders (default: one run of each plant from the shipped "
                  "suites: sim-slider-plane-dahi-exp, sim-arm-sine-dahi-exp, and "
                  "exp-clamped-dahi-exp shortened to 22 s)")
      ->type_name("");
  AddPresetsOption(cmd);
  AddPluginOption(cmd);
  cmd->add_option("--set", args->sets, "override a value: /json/pointer=VALUE; repeatable")
      ->type_name("POINTER=VALUE");
  cmd->add_option("--only", args->only,
                  "bench only the runs matching this shell pattern (without scenarios: among the "
                  "default runs)")
      ->type_name("PATTERN");
  cmd->add_option("--rounds", args->rounds, "timed rounds, each a harness and a raw loop")
      ->type_name("N")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--duration", args->duration_s,
                  "simulate this long instead of each scenario's /task/duration_s [s]")
      ->type_name("SECONDS")
      ->check(CLI::PositiveNumber);
  cmd->add_option(
         "--json", args->json,
         "also write the results as JSON in Google Benchmark's layout, which its compare.py "
         "compares ('-': stdout)")
      ->type_name("FILE");
  cmd->add_flag("--no-rss", args->no_rss, "do not measure peak RSS (one more run per scenario)");
  cmd->callback([args, exit_code] {
    std::vector<Job> jobs;
    auto add = [&](const std::vector<std::string>& paths, std::vector<std::string> sets,
                   const std::vector<std::string>& only) {
      for (Scenario& s : LoadAll(paths, sets, only)) jobs.push_back({std::move(s), sets});
    };
    if (args->scenarios.empty()) {
      // The shipped suites of the installation or source tree this binary belongs to.
      const std::string suites = DataPath(Data::kSuites);
      if (suites.empty())
        throw InputError(DataNotFound(Data::kSuites) +
                         "; forcebench bench without scenarios benches their runs (or name "
                         "scenarios)");
      for (const DefaultRun& d : Defaults()) {
        const std::string file = suites + "/" + d.file;
        if (!std::filesystem::is_regular_file(file))
          throw InputError(file +
                           ": not found; forcebench bench without scenarios benches the "
                           "shipped suites' runs (or name scenarios)");
        std::vector<std::string> sets = d.sets;
        sets.insert(sets.end(), args->sets.begin(), args->sets.end());
        if (args->duration_s > 0) sets.push_back(DurationSet(args->duration_s));
        // --only picks among the default runs (none given: all three).
        if (MatchesAny(d.run, args->only)) add({file}, sets, {d.run});
      }
      if (jobs.empty()) {
        std::string names;
        for (const DefaultRun& d : Defaults())
          names += (names.empty() ? "" : ", ") + std::string(d.run);
        throw InputError("--only: matches none of the default runs (" + names +
                         "); name scenario files to bench other runs");
      }
    } else {
      std::vector<std::string> sets = args->sets;
      if (args->duration_s > 0) sets.push_back(DurationSet(args->duration_s));
      add(args->scenarios, sets, args->only);
    }
    if (!args->json.empty() && args->json != "-") CheckJsonPath(args->json);
    BenchOptions o;
    o.rounds = args->rounds;
    // Peak RSS first: a child's ru_maxrss includes what this process held when it started
    // the child (Linux keeps the pre-exec high-water mark), so it is measured before the
    // benchmark holds its recordings.
    std::vector<double> rss(jobs.size(), -1.0);
    if (!args->no_rss)
      for (std::size_t i = 0; i < jobs.size(); ++i) rss[i] = PeakRssMb(jobs[i]);
    std::vector<BenchRun> runs;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      std::fprintf(stderr, "bench: %s (%d rounds)\n", jobs[i].scenario.name.c_str(), o.rounds);
      try {
        runs.push_back(BenchScenario(jobs[i].scenario, o));
      } catch (const BenchRunFailed& e) {
        std::fprintf(stderr, "forcebench: bench: %s\n", OneLine(e.what()).c_str());
        *exit_code = kExitRunFailed;
        return;
      }
      runs.back().peak_rss_mb = rss[i];
    }
    // With the JSON on stdout, the table goes to stderr.
    FILE* table = args->json == "-" ? stderr : stdout;
    std::fprintf(table, "%s", BenchTable(runs).c_str());
    std::fprintf(
        table,
        "harness/raw: CPU time of the harness's loop over a raw mj_step loop replaying every "
        "step's inputs on the same compiled model from the same state, per interleaved round; "
        "RTF: simulated s per CPU s; peak RSS: a forcebench run of it without key frames\n");
    if (!args->json.empty()) {
      const std::string text = BenchJson(runs, o).dump(2) + "\n";
      if (args->json == "-") {
        std::printf("%s", text.c_str());
      } else {
        WriteFileAtomic(args->json, text);
      }
    }
    *exit_code = kExitOk;
  });
}

}  // namespace fb
