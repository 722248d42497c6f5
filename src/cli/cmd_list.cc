// forcebench list : the files of a folder by kind, controllers with their parameters, presets,
// models.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "cli/commands.h"
#include "cli/file_kind.h"
#include "cli/reference.h"
#include "control/registry.h"
#include "core/errors.h"
#include "core/text.h"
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

// At most max bytes of one-line text, cut at the end (on a UTF-8 boundary) with "...": a
// listing shows where a description starts; the file holds it whole.
std::string Shortened(const std::string& text, std::size_t max) {
  if (text.size() <= max) return text;
  std::size_t cut = max - 3;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + "...";
}

// The .json files below root, grouped by kind (cli/file_kind.h), each with its description.
void ListFiles(const std::string& root) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    std::printf("scenarios (in %s):\n", root.c_str());
    return;
  }
  const FolderFiles files = FilesIn(root);
  std::map<FileKind, std::vector<std::string>> by_kind;
  by_kind[FileKind::kScenario] = files.scenarios;
  for (const auto& [f, kind] : files.others) by_kind[kind].push_back(f);
  bool first = true;
  for (const FileKindInfo& k : FileKinds()) {
    const std::vector<std::string>& list = by_kind[k.kind];
    // Scenarios always have their heading (it names the folder); other kinds when there are any.
    if (list.empty() && k.kind != FileKind::kScenario) continue;
    std::printf("%s%s (in %s; %s):\n", first ? "" : "\n", k.plural, root.c_str(), k.verb);
    first = false;
    for (const std::string& f : list) {
      std::string desc;
      try {
        const auto j = LoadStrictJsonFile(f);
        for (const char* key : {"description", "derivation"})
          if (desc.empty() && j.contains(key) && j[key].is_string())
            desc = j[key].get<std::string>();
      } catch (const std::exception&) {
        desc = "(unreadable)";
      }
      std::printf("  %-44s %s\n", f.c_str(), Shortened(OneLine(desc), 120).c_str());
    }
  }
}

}  // namespace

void AddListCommand(CLI::App& app, int* exit_code) {
  auto dir = std::make_shared<std::string>("scenarios");
  auto reference = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "list",
      "List the files of a folder by kind (scenarios, sweeps, tune files, presets, claims, "
      "baselines), the controllers and their parameters, the presets and the models");
  AddPresetsOption(cmd);
  AddPluginOption(cmd);
  cmd->add_option("--scenarios", *dir, "folder whose files are listed")
      ->type_name("DIR")
      ->capture_default_str();
  cmd->add_flag("--reference", *reference,
                "print the scenario reference (every section, key, default, range) as Markdown");
  cmd->callback([dir, reference, exit_code] {
    if (*reference) {
      PrintScenarioReference(stdout);
      *exit_code = kExitOk;
      return;
    }
    ListFiles(*dir);
    std::printf("\ncontrollers (/control/controller/type):\n");
    const ScenarioSchema& schema = DefaultSchema();
    for (const SectionType& t : schema.controllers) {
      const ControllerEntry* e = FindController(t.name);
      const bool plugin = e != nullptr && e->origin != "built-in";
      std::printf("  %s: %s%s\n", t.name.c_str(), t.summary.c_str(),
                  plugin ? (" (plugin " + e->origin + ")").c_str() : "");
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
