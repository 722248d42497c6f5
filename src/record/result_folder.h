// A run's result folder (SPEC §8). Every file is written under a temporary name unique to the
// writer and renamed, so the folder never holds a half-written file; metrics.json is written
// last and marks the run complete (a stale one is removed first). Several processes may write
// the same run into one folder at once: a ResultFolder holds the folder's lock (flock on
// .forcebench.lock) while it lives, so they take turns and the last complete result stands.
#pragma once

#include <string>

namespace fb {

// Writes content to path via a temporary name unique to this process and thread, and
// rename(2). Throws InputError naming the path.
void WriteFileAtomic(const std::string& path, const std::string& content);

class ResultFolder {
 public:
  // Creates dir (and parents), waits for its lock, and removes a stale metrics.json. Throws
  // InputError naming the folder when it cannot be created, written or locked.
  explicit ResultFolder(std::string dir);
  ~ResultFolder();
  ResultFolder(const ResultFolder&) = delete;
  ResultFolder& operator=(const ResultFolder&) = delete;

  const std::string& dir() const { return dir_; }
  std::string Path(const std::string& file) const { return dir_ + "/" + file; }
  void Write(const std::string& file, const std::string& content) const;

 private:
  std::string dir_;
  int lock_fd_ = -1;
};

}  // namespace fb
