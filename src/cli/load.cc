#include <algorithm>
#include <filesystem>
#include <map>

#include "cli/commands.h"
#include "core/errors.h"

namespace fb {

bool IsScenarioFileName(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name = p.filename().string();
  const std::string suffix = ".baseline.json";
  const bool baseline = name.size() > suffix.size() &&
                        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  return p.extension() == ".json" && name != "claims.json" && !baseline;
}

std::vector<std::string> ExpandScenarioPaths(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const std::string& a : args) {
    if (fs::is_directory(a)) {
      std::vector<std::string> files;
      for (const auto& e : fs::recursive_directory_iterator(a))
        if (IsScenarioFileName(e.path().string())) files.push_back(e.path().string());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw InputError(a + ": the folder holds no .json scenario");
      out.insert(out.end(), files.begin(), files.end());
    } else {
      out.push_back(a);
    }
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
