// forcebench list : scenarios, controllers with their parameters, presets, models.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/reference.h"
#include "core/errors.h"
#include "plant/mujoco/model_files.h"
#include "scenario/json_strict.h"
#include "scenario/preset_file.h"

namespace fb {
namespace {

void PrintTable(const ParamTable& t) {
  for (const ParamSpec& p : t) {
    const std::string def = DefaultText(p);
    std::printf("    %-22s default %-10s %s; %s\n", p.name.c_str(), def.c_str(),
                p.RangeText().c_str(), p.description.c_str());
  }
}

void ListScenarios(const std::string& root) {
  namespace fs = std::filesystem;
  std::printf("scenarios (in %s):\n", root.c_str());
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return;
  std::vector<std::string> files;
  fs::recursive_directory_iterator it(root, ec), end;
  for (; !ec && it != end; it.increment(ec))
    if (IsScenarioFileName(it->path().string())) files.push_back(it->path().string());
  if (ec) throw InputError(root + ": cannot read the folder (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) {
    std::string desc;
    try {
      const auto j = LoadStrictJsonFile(f);
      if (j.contains("description") && j["description"].is_string())
        desc = j["description"].get<std::string>();
    } catch (const std::exception&) {
      desc = "(unreadable)";
    }
    std::printf("  %-44s %s\n", f.c_str(), desc.c_str());
  }
}

}  // namespace

void AddListCommand(CLI::App& app, int* exit_code) {
  auto dir = std::make_shared<std::string>("scenarios");
  auto markdown = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("list",
                                     "List scenarios, controllers and their parameters, presets, "
                                     "models");
  AddPresetsOption(cmd);
  cmd->add_option("--scenarios", *dir, "folder searched for scenario files")->capture_default_str();
  cmd->add_flag("--markdown", *markdown,
                "print the scenario reference (every section, key, default, range) as Markdown");
  cmd->callback([dir, markdown, exit_code] {
    if (*markdown) {
      PrintScenarioReference(stdout);
      *exit_code = kExitOk;
      return;
    }
    ListScenarios(*dir);
    std::printf("\ncontrollers (/control/controller/type):\n");
    const ScenarioSchema& schema = DefaultSchema();
    for (const SectionType& t : schema.controllers) {
      std::printf("  %s: %s\n", t.name.c_str(), t.summary.c_str());
      PrintTable(t.table);
    }
    std::printf("\npresets (/control/controller/preset; searched in");
    for (const std::string& d : PresetSearchPath()) std::printf(" %s", d.c_str());
    std::printf("):\n");
    const PresetListing listing = ListPresets(schema.controllers);
    for (std::size_t i = 0; i < listing.presets.size(); ++i) {
      const Preset& p = listing.presets[i];
      std::printf("  %s for %s%s:", p.name.c_str(), p.controller.c_str(),
                  p.mode.empty() ? "" : (" mode " + p.mode).c_str());
      for (const PresetValue& v : p.values) {
        if (v.choice.empty())
          std::printf(" %s=%g", v.name.c_str(), v.number);
        else
          std::printf(" %s=%s", v.name.c_str(), v.choice.c_str());
      }
      std::printf("\n      from %s%s\n", p.source.c_str(),
                  listing.shadowed[i] ? " (shadowed by the same preset in an earlier folder)" : "");
      if (!p.scaling.rules.empty()) {
        std::printf("      scaled from f_d = %g N, T = %g s:", p.scaling.force_N,
                    p.scaling.period_s);
        for (const auto& [name, rule] : p.scaling.rules)
          std::printf(" %s by %s", name.c_str(), rule.c_str());
        std::printf("\n");
      }
      std::printf("      %s\n", p.rationale.c_str());
    }
    std::printf("\nmodels (in %s):\n", ModelsDir().c_str());
    namespace fs = std::filesystem;
    std::vector<std::string> models;
    std::error_code ec;
    for (fs::directory_iterator it(ModelsDir(), ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".xml") models.push_back(it->path().filename().string());
    std::sort(models.begin(), models.end());
    for (const std::string& m : models) std::printf("  %s\n", m.c_str());
    *exit_code = kExitOk;
  });
}

}  // namespace fb
