// What produced a run, as a baseline records it beside the run's metrics (its fingerprint): the
// resolved scenario and its hash, the hash of model.xml, the controller's identity (its type,
// and for a plugin the file's name and the SHA-256 of its bytes), forcebench's and MuJoCo's
// versions. check compares these before any metric, so that a baseline made from other inputs
// cannot pass by matching numbers (docs/reference/baseline.md).
//
//   {"scenario_sha256": "…", "model_sha256": "…",
//    "controller": {"type": "vd-admittance", "plugin": "libvd_admittance.so",
//                   "plugin_sha256": "…"},
//    "forcebench_version": "0.1.0", "mujoco_version": 222,
//    "scenario": {…scenario.resolved.json without UnfingerprintedScenarioPointers…}}
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gate/results.h"

namespace fb::gate {

// The canonical text of a JSON value, which the scenario's hash is taken of: object keys
// sorted, no white space, a whole number of magnitude below 2^53 written as an integer (1.0 is
// 1), any other number with 17 significant digits, strings as JSON writes them.
std::string CanonicalJson(const nlohmann::json& j);

// The values of scenario.resolved.json outside the fingerprint, as JSON pointers: they do not
// change what a run computes. The name is the baseline's key for the run, the description is
// prose, the outputs say which files are written (rendering reads the simulation, never changes
// it), and the preset names where the controller's values came from (a file's path differs
// between checkouts), while the values themselves are in the scenario.
const std::vector<std::string>& UnfingerprintedScenarioPointers();

// The inputs of the run whose metrics document is metrics, from its folder (scenario.resolved.json
// read with load, model.xml). A file that is missing leaves its keys out and is named in
// *missing ("scenario.resolved.json", "model.xml"); a version metrics.json lacks is left out.
nlohmann::json ReadRunInputs(const std::string& folder, const nlohmann::json& metrics,
                             const JsonLoader& load, std::vector<std::string>* missing = nullptr);

// Run name -> its inputs, for the runs of a RunSet that have a folder.
using InputSet = std::map<std::string, nlohmann::json>;
InputSet ReadInputs(const RunSet& runs, const std::map<std::string, std::string>& folders,
                    const JsonLoader& load);

// Throws InputError "<source>: <at>/<key>: …" unless j is an inputs object as ReadRunInputs
// writes it (every key optional, each of its type, a hash 64 hex digits).
void CheckInputs(const nlohmann::json& j, const std::string& source, const std::string& at);

// How current differs from recorded, one entry per item, in the order of the fingerprint:
//   /workpiece/profile: "sine" → "slope"                 (a scenario value, by its pointer)
//   /workpiece/slope_grade: (none) → 0.1
//   model.xml: sha256 3f2a91c0e5d1… → 77b0e1d2a4c9…
//   controller plugin: libvd_admittance.so → libmine.so
//   forcebench version: "0.1.0" → "0.2.0"
// Empty when they agree.
std::vector<std::string> DiffInputs(const nlohmann::json& recorded, const nlohmann::json& current);

}  // namespace fb::gate
