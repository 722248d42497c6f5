// Preset files (docs/reference/preset.md): one JSON object per file naming a controller's parameter
// values, with the derivation written beside the numbers, read as strictly as scenario files.
//
//   {"name": "paper-sim", "controller": "dahi", "mode": "exp", "derivation": "...",
//    "values": {"alpha_per_N": 0.2, ...},
//    "scaling": {"force_N": 30, "period_s": 0.004, "derivation": "...",
//                "rules": {"alpha_per_N": "1/f_d", "U": "eq43"}}}     ("scaling" optional)
//
// A scenario names a preset by name (looked up in the search folders) or by the path of its
// file (a value ending in .json, relative to the scenario file).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/section.h"

namespace fb {

// Scaling rules: the factor a value at the preset's reference point is multiplied by.
//   "1/f_d"        f_d,ref / f_d                                     (e.g. α·f_d held)
//   "eq43"         g(m_d, b_d, T) / g(m_d,ref, b_d,ref, T_ref), g = (m_d + b_d T)/(b_d T)
//   "1/sigma_max"  σ_max,ref / σ_max                                  (recip: U·σ_max held)
const std::vector<std::string>& PresetScalingRules();

// What a rule scales with, from the scenario being loaded.
struct PresetTask {
  double force_N = 0.0;
  double period_s = 0.0;
  double m_d_kg = 0.0, b_d_N_s_per_m = 0.0, sigma_max = 0.0;  // the values finally used
};
// The factor of rule for preset p at task t (exactly 1 at the preset's reference point).
double PresetScaleFactor(const Preset& p, const std::string& rule, const PresetTask& t);

// Validates doc as a preset file against the controllers' declarations: unknown key, wrong
// type, unknown parameter or out-of-range value is an InputError "<source>: <pointer>: ...".
Preset ReadPresetJson(const nlohmann::json& doc, const std::string& source,
                      const std::vector<SectionType>& controllers);
Preset LoadPresetFile(const std::string& path, const std::vector<SectionType>& controllers);

// The shipped presets' folder (core/data_paths.h): share/forcebench/presets of the installation
// the running code belongs to, or the source tree's scenarios/presets in a build-tree run; ""
// when there is neither.
std::string ShippedPresetsDir();
// The folders searched for a preset named in a scenario, first match wins: the entries of
// $FORCEBENCH_PRESET_PATH (':'-separated), then the shipped folder (when there is one).
std::vector<std::string> PresetSearchPath();
// Puts dir (made absolute) first in $FORCEBENCH_PRESET_PATH of this process, so that the
// workers it starts search it too (--presets DIR). Throws InputError if dir is not a folder.
void AddPresetFolder(const std::string& dir);

// Every preset of the search path, folder by folder (each folder's *.json files sorted by name).
// shadowed[i] is true when an earlier folder has a preset of the same name, controller and mode.
struct PresetListing {
  std::vector<Preset> presets;
  std::vector<bool> shadowed;
};
PresetListing ListPresets(const std::vector<SectionType>& controllers);

// True for a preset reference that names a file rather than a preset.
bool IsPresetPath(const std::string& ref);
// The preset for (name, controller, mode) from the search path; nullptr-like empty optional is
// reported by returning false. A bad file on the way is an InputError naming it.
bool FindNamedPreset(const std::vector<SectionType>& controllers, const std::string& name,
                     const std::string& controller, const std::string& mode, Preset* out);
// The names of the presets of the search path for (controller, mode), in search order.
std::vector<std::string> PresetNamesFor(const std::vector<SectionType>& controllers,
                                        const std::string& controller, const std::string& mode);
// The absolute path of a preset file reference made in the scenario file `source` (relative
// to the scenario's folder when source is a file, else to the current folder).
std::string PresetPathFor(const std::string& ref, const std::string& source);

}  // namespace fb
