#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <tuple>

#include "cli/commands.h"
#include "cli/file_kind.h"
#include "core/errors.h"
#include "core/text.h"
#include "core/ticks.h"
#include "runner/report.h"
#include "scenario/json_strict.h"
#include "scenario/preset_file.h"

namespace fb {

void AddPresetsOption(CLI::App* cmd) {
  cmd->add_option_function<std::vector<std::string>>(
         "--presets",
         [](const std::vector<std::string>& dirs) {
           // The last one given is searched first; every one before the shipped presets.
           for (const std::string& d : dirs) AddPresetFolder(d);
         },
         "folder of preset files searched before the shipped ones (also FORCEBENCH_PRESET_PATH); "
         "repeatable")
      ->type_name("DIR");
}

std::vector<std::string>& PluginArguments() {
  static std::vector<std::string> paths;
  return paths;
}

void AddPluginOption(CLI::App* cmd) {
  cmd->add_option("--plugin", PluginArguments(),
                  "load controllers from a plugin (.so) or a folder of them; repeatable; "
                  "FORCEBENCH_PLUGINS=PATH:PATH adds more")
      ->type_name("PATH")
      ->allow_extra_args(false);  // one path per --plugin: what follows is the command's
}

ScenarioPaths ExpandScenarioPaths(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  ScenarioPaths out;
  for (const std::string& a : args) {
    std::error_code ec;
    if (a.empty()) throw InputError("a scenario argument is empty; expected a file or a folder");
    if (!fs::is_directory(a, ec)) {
      out.files.push_back(a);  // a file, or a path the loader reports as unreadable
      continue;
    }
    const FolderFiles f = FilesIn(a);
    const std::string skipped = f.SkippedText();
    if (f.scenarios.empty())
      throw InputError(a + ": the folder holds no .json scenario" +
                       (skipped.empty() ? "" : "; it holds " + skipped));
    if (!skipped.empty()) out.notes.push_back(a + ": skipped " + skipped);
    out.files.insert(out.files.end(), f.scenarios.begin(), f.scenarios.end());
  }
  return out;
}

std::vector<Scenario> LoadAll(const std::vector<std::string>& paths,
                              const std::vector<std::string>& set_args,
                              const std::vector<std::string>& only, bool quiet) {
  std::vector<Override> overrides;
  for (const std::string& s : set_args) overrides.push_back(ParseOverride(s));
  const ScenarioPaths files = ExpandScenarioPaths(paths);
  std::vector<Scenario> all;
  std::vector<std::string> names;                // every run the files define, for --only
  std::map<std::string, std::string> source_of;  // run name -> the file it came from
  for (const std::string& p : files.files) {
    const nlohmann::json doc = LoadStrictJsonFile(p);
    ExpectKind(p, doc, FileKind::kScenario);
    for (const std::string& n : RunNamesOf(doc)) names.push_back(n);
    for (Scenario& s : LoadScenarioJson(doc, p, overrides, only)) {
      const auto [it, fresh] = source_of.emplace(s.name, s.source);
      if (!fresh)
        throw InputError(s.source + ": run \"" + s.name + "\" is also defined by " + it->second +
                         "; run names must be unique within one invocation (they name the "
                         "result folders)");
      all.push_back(std::move(s));
    }
  }
  if (all.empty() && !only.empty()) {
    std::string patterns;
    for (const std::string& o : only) patterns += (patterns.empty() ? "" : " ") + Quoted(o);
    throw InputError("--only " + patterns +
                     ": no run matches; the runs are: " + NameList(names, 12));
  }
  if (!quiet)
    for (const std::string& n : files.notes)
      std::fprintf(stderr, "forcebench: %s\n", OneLine(n).c_str());
  return all;
}

std::vector<PreparedRun> PrepareAll(const std::vector<Scenario>& scenarios) {
  std::vector<PreparedRun> out;
  out.reserve(scenarios.size());
  for (const Scenario& s : scenarios) out.push_back(Prepare(s));
  return out;
}

void WarnShortTracking(const std::vector<Scenario>& scenarios) {
  // One line per file, duration and shortest duration: a file's variants usually share them.
  using Key = std::tuple<std::string, double, double>;  // source, duration_s, shortest
  std::map<Key, std::vector<std::string>> runs;
  std::vector<Key> order;
  for (const Scenario& s : scenarios) {
    const double need = ShortestJudgedDuration(s);
    if (!(need > 0.0) || TicksIn(s.task.duration_s, s.period_s()) >= TicksIn(need, s.period_s()))
      continue;
    const Key key{s.source, s.task.duration_s, need};
    auto [it, fresh] = runs.emplace(key, std::vector<std::string>{});
    if (fresh) order.push_back(key);
    it->second.push_back(s.name);
  }
  for (const Key& key : order) {
    const std::vector<std::string>& names = runs[key];
    const std::string what =
        names.size() == 1 ? "run " + names[0]
                          : std::to_string(names.size()) + " runs (" + NameList(names, 3) + ")";
    std::fprintf(stderr,
                 "forcebench: warning: %s: %s: duration_s = %s s is too short for a stability "
                 "verdict (it would be undetermined); the shortest duration_s that gives one is "
                 "%s s\n",
                 OneLine(std::get<0>(key)).c_str(), OneLine(what).c_str(),
                 NumberText(std::get<1>(key)).c_str(), NumberText(std::get<2>(key), 10).c_str());
  }
}

}  // namespace fb
