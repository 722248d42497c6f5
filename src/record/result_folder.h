// A run's result folder (docs/reference/results.md). Every file is written under a temporary name
// unique to the writer and renamed, so the folder never holds a half-written file; metrics.json is
// written last and marks the run complete (a stale one is removed first). Several processes may
// write the same run into one folder at once: a ResultFolder holds the folder's lock (flock on
// .forcebench.lock) while it lives, so they take turns and the last complete result stands.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace fb {

// Writes content to path via a temporary name unique to this process and thread, and
// rename(2). Throws InputError naming the path.
void WriteFileAtomic(const std::string& path, const std::string& content);

// Hands its bytes to the file being written, in pieces.
using ByteSink = std::function<void(const char* data, std::size_t n)>;
// As WriteFileAtomic, with the content produced piece by piece by produce(sink), so it is never
// held whole. When produce throws, or a write fails, the temporary file is removed and path is
// left as it was: a half-written file never takes the finished name.
void WriteFileAtomicStreamed(const std::string& path,
                             const std::function<void(const ByteSink& sink)>& produce);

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
  void WriteStreamed(const std::string& file,
                     const std::function<void(const ByteSink& sink)>& produce) const;

 private:
  std::string dir_;
  int lock_fd_ = -1;
};

}  // namespace fb
