#include <algorithm>
#include <filesystem>
#include <map>

#include "cli/commands.h"
#include "core/errors.h"
#include "scenario/preset_file.h"

namespace fb {

bool IsScenarioFileName(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name = p.filename().string();
  const auto ends_with = [&](const std::string& suffix) {
    return name.size() > suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  const bool preset = ends_with(".preset.json") || p.parent_path().filename() == "presets";
  return p.extension() == ".json" && name != "claims.json" && !ends_with(".baseline.json") &&
         !preset;
}

void AddPresetsOption(CLI::App* cmd) {
  cmd->add_option_function<std::vector<std::string>>(
      "--presets",
      [](const std::vector<std::string>& dirs) {
        // The last one given is searched first; every one before the shipped presets.
        for (const std::string& d : dirs) AddPresetFolder(d);
      },
      "folder of preset files searched before the shipped ones (also FORCEBENCH_PRESET_PATH); "
      "repeatable");
}

std::vector<std::string> ExpandScenarioPaths(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const std::string& a : args) {
    // No call here may throw on a user's path (a symlink loop, a name too long, a folder that
    // cannot be read): each failure is an InputError naming the path.
    std::error_code ec;
    if (a.empty()) throw InputError("a scenario argument is empty; expected a file or a folder");
    if (!fs::is_directory(a, ec)) {
      out.push_back(a);  // a file, or a path the loader reports as unreadable
      continue;
    }
    std::vector<std::string> files;
    fs::recursive_directory_iterator it(a, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      // A folder whose name ends in .json is a folder, not a scenario. Anything else (a file, a
      // broken link) is kept, and the loader names what is wrong with it.
      std::error_code ec2;
      if (IsScenarioFileName(it->path().string()) && !it->is_directory(ec2))
        files.push_back(it->path().string());
    }
    if (ec) throw InputError(a + ": cannot read the folder (" + ec.message() + ")");
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(a + ": the folder holds no .json scenario");
    out.insert(out.end(), files.begin(), files.end());
  }
  return out;
}

std::vector<Scenario> LoadAll(const std::vector<std::string>& paths,
                              const std::vector<std::string>& set_args,
                              const std::vector<std::string>& only) {
  std::vector<Override> overrides;
  for (const std::string& s : set_args) overrides.push_back(ParseOverride(s));
  std::vector<Scenario> all;
  std::map<std::string, std::string> source_of;  // run name -> the file it came from
  for (const std::string& p : ExpandScenarioPaths(paths)) {
    for (Scenario& s : LoadScenarioFile(p, overrides, only)) {
      const auto [it, fresh] = source_of.emplace(s.name, s.source);
      if (!fresh)
        throw InputError(s.source + ": run \"" + s.name + "\" is also defined by " + it->second +
                         "; run names must be unique within one invocation (they name the "
                         "result folders)");
      all.push_back(std::move(s));
    }
  }
  if (all.empty() && !only.empty()) throw InputError("--only: no run matches the given patterns");
  return all;
}

std::vector<PreparedRun> PrepareAll(const std::vector<Scenario>& scenarios) {
  std::vector<PreparedRun> out;
  out.reserve(scenarios.size());
  for (const Scenario& s : scenarios) out.push_back(Prepare(s));
  return out;
}

}  // namespace fb
