// The kinds of JSON file forcebench reads, told from the document itself: its `kind` key where
// it has one (claims, baselines), else its shape, the top-level keys only that kind has. One
// classifier serves every verb: a folder given to run or validate yields its scenarios and a
// count of the rest, a file given to the wrong verb is named as what it is with the verb that
// takes it, and list groups the files by kind.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fb {

enum class FileKind { kScenario, kSweep, kTune, kPreset, kClaims, kBaseline };

struct FileKindInfo {
  FileKind kind;
  const char* name;    // "sweep file"
  const char* plural;  // "sweep files"
  const char* verb;    // what takes it: "forcebench sweep"
};
// Every kind, scenarios first.
const std::vector<FileKindInfo>& FileKinds();
const FileKindInfo& InfoOf(FileKind kind);

// What doc is, and why: the key that told ("/axes"), "" for a scenario (the kind of any
// document that is no other, so that the scenario loader names what is wrong with it).
struct Classified {
  FileKind kind = FileKind::kScenario;
  std::string key;
};
Classified ClassifyJson(const nlohmann::json& doc);
// The file's kind; a file that cannot be read or parsed counts as a scenario (its loader then
// reports why it cannot be read).
Classified ClassifyFile(const std::string& path);

// Throws InputError unless the file at path (parsed as doc) is of kind `want`: "X: a sweep file
// (it has /axes), not a scenario; forcebench sweep takes it".
void ExpectKind(const std::string& path, const nlohmann::json& doc, FileKind want);

// The .json files below a folder, sorted, split by kind.
struct FolderFiles {
  std::vector<std::string> scenarios;
  std::vector<std::pair<std::string, FileKind>> others;
  // "6 files that are not scenarios: 3 claims files (forcebench check --claims), ..." or "".
  std::string SkippedText() const;
};
FolderFiles FilesIn(const std::string& folder);

}  // namespace fb
