// A run's result folder (SPEC §8). Every file is written under a temporary name and renamed,
// so the folder never holds a half-written file; metrics.json is written last and marks the
// run complete (a stale one is removed first).
#pragma once

#include <string>

namespace fb {

// Writes content to path via path + ".tmp" and rename(2). Throws InputError naming the path.
void WriteFileAtomic(const std::string& path, const std::string& content);

class ResultFolder {
 public:
  // Creates dir (and parents) and checks that it can be written; removes a stale metrics.json.
  // Throws InputError naming the folder when it cannot be created or written.
  explicit ResultFolder(std::string dir);

  const std::string& dir() const { return dir_; }
  std::string Path(const std::string& file) const { return dir_ + "/" + file; }
  void Write(const std::string& file, const std::string& content) const;

 private:
  std::string dir_;
};

}  // namespace fb
