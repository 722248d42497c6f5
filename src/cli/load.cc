#include <algorithm>
#include <filesystem>

#include "cli/commands.h"
#include "core/errors.h"
#include "record/renderer.h"
#include "runner/plant_factory.h"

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
  for (const std::string& p : ExpandScenarioPaths(paths)) {
    std::vector<Scenario> v = LoadScenarioFile(p, overrides, only);
    all.insert(all.end(), v.begin(), v.end());
  }
  if (all.empty() && !only.empty()) throw InputError("--only: no run matches the given patterns");
  // Building each plant checks what only the model can tell (reachability of the arm's path,
  // model files, names), before anything runs or is written.
  for (const Scenario& s : all) {
    const std::unique_ptr<Plant> plant = MakePlant(s);
    try {
      CheckFrameSettings(plant->model(), s.plant.values.Choice("model"),
                         FrameSettingsFrom(s.outputs), s.period_s());
    } catch (const InputError& e) {
      throw InputError(s.source + ": " + e.what());
    }
  }
  return all;
}

}  // namespace fb
