#include <algorithm>
#include <filesystem>

#include "cli/commands.h"
#include "core/errors.h"
#include "record/renderer.h"
#include "runner/plant_factory.h"

namespace fb {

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
      if (it->path().extension() == ".json" && !it->is_directory(ec2))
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
