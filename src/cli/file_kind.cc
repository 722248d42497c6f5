#include "cli/file_kind.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "core/errors.h"
#include "scenario/json_strict.h"

namespace fb {
namespace {

using json = nlohmann::json;

// How each kind is told from a document: the value of its `kind` key, or a top-level key only
// it has, with the type that kind gives it (a scenario whose misspelt section happens to share
// a name is still a scenario, and its loader names the key). Tried in this order; a document
// none of them fits is a scenario.
enum class Type { kArray, kObject, kString, kAny };
struct Signature {
  FileKind kind;
  const char* kind_value;  // "" when the kind has no `kind` key
  std::vector<std::pair<const char*, Type>> keys;
};
const std::vector<Signature>& Signatures() {
  static const std::vector<Signature> kSignatures = {
      {FileKind::kClaims, "forcebench-claims", {{"claims", Type::kArray}}},
      {FileKind::kBaseline,
       "forcebench-baseline",
       {{"tolerances", Type::kObject}, {"made_from", Type::kAny}}},
      {FileKind::kSweep, "", {{"axes", Type::kArray}, {"base", Type::kArray}}},
      {FileKind::kTune, "", {{"training", Type::kArray}, {"parameters", Type::kArray}}},
      {FileKind::kPreset, "", {{"values", Type::kObject}, {"controller", Type::kString}}},
  };
  return kSignatures;
}

bool Is(const json& j, Type t) {
  switch (t) {
    case Type::kArray:
      return j.is_array();
    case Type::kObject:
      return j.is_object();
    case Type::kString:
      return j.is_string();
    case Type::kAny:
      return true;
  }
  return false;
}

}  // namespace

const std::vector<FileKindInfo>& FileKinds() {
  static const std::vector<FileKindInfo> kKinds = {
      {FileKind::kScenario, "scenario", "scenarios", "forcebench run"},
      {FileKind::kSweep, "sweep file", "sweep files", "forcebench sweep"},
      {FileKind::kTune, "tune file", "tune files", "forcebench tune"},
      {FileKind::kPreset, "preset file", "preset files", "/control/controller/preset"},
      {FileKind::kClaims, "claims file", "claims files", "forcebench check --claims"},
      {FileKind::kBaseline, "baseline file", "baseline files", "forcebench check --baseline"},
  };
  return kKinds;
}

const FileKindInfo& InfoOf(FileKind kind) {
  for (const FileKindInfo& k : FileKinds())
    if (k.kind == kind) return k;
  return FileKinds().front();
}

Classified ClassifyJson(const json& doc) {
  if (!doc.is_object()) return {};
  for (const Signature& s : Signatures()) {
    if (s.kind_value[0] != '\0' && doc.contains("kind") && doc["kind"] == s.kind_value)
      return {s.kind, "/kind"};
    for (const auto& [k, type] : s.keys)
      if (doc.contains(k) && Is(doc[k], type)) return {s.kind, std::string("/") + k};
  }
  return {};
}

Classified ClassifyFile(const std::string& path) {
  try {
    return ClassifyJson(LoadStrictJsonFile(path));
  } catch (const InputError&) {
    return {};
  }
}

void ExpectKind(const std::string& path, const json& doc, FileKind want) {
  const Classified c = ClassifyJson(doc);
  if (c.kind == want) return;
  const FileKindInfo& is = InfoOf(c.kind);
  const std::string how = c.kind == FileKind::kPreset
                              ? "a scenario names it in /control/controller/preset"
                              : std::string(is.verb) + " takes it";
  throw InputError(path + ": this is a " + is.name +
                   (c.key.empty() ? "" : " (it has " + c.key + ")") + ", not a " +
                   InfoOf(want).name + "; " + how);
}

FolderFiles FilesIn(const std::string& folder) {
  namespace fs = std::filesystem;
  // No call here may throw on a user's path (a symlink loop, a name too long, a folder that
  // cannot be read): each failure is an InputError naming the path.
  std::error_code ec;
  std::vector<std::string> files;
  fs::recursive_directory_iterator it(folder, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    // A folder whose name ends in .json is a folder, not a file. Anything else (a file, a
    // broken link) is kept, and the loader names what is wrong with it.
    std::error_code ec2;
    if (it->path().extension() == ".json" && !it->is_directory(ec2))
      files.push_back(it->path().string());
  }
  if (ec) throw InputError(folder + ": cannot read the folder (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  FolderFiles out;
  for (const std::string& f : files) {
    const FileKind k = ClassifyFile(f).kind;
    if (k == FileKind::kScenario)
      out.scenarios.push_back(f);
    else
      out.others.emplace_back(f, k);
  }
  return out;
}

std::string FolderFiles::SkippedText() const {
  if (others.empty()) return "";
  std::map<FileKind, std::size_t> count;
  for (const auto& [file, kind] : others) ++count[kind];
  const auto files = [](std::size_t n) {
    return std::to_string(n) + (n == 1 ? " file" : " files");
  };
  std::string t = files(others.size()) +
                  (others.size() == 1 ? " that is not a scenario: " : " that are not scenarios: ");
  bool first = true;
  for (const FileKindInfo& k : FileKinds()) {
    const auto it = count.find(k.kind);
    if (it == count.end()) continue;
    t += std::string(first ? "" : ", ") + std::to_string(it->second) + " " +
         (it->second == 1 ? k.name : k.plural) + " (" + k.verb + ")";
    first = false;
  }
  return t;
}

}  // namespace fb
