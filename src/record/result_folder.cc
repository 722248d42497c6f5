#include "record/result_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/errors.h"

namespace fb {

namespace {

// A temporary name no other writer uses: this process, and a counter for its threads.
std::string TempName(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  return path + ".tmp." + std::to_string(getpid()) + "." + std::to_string(++counter);
}

}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& content) {
  WriteFileAtomicStreamed(
      path, [&content](const ByteSink& sink) { sink(content.data(), content.size()); });
}

void WriteFileAtomicStreamed(const std::string& path,
                             const std::function<void(const ByteSink& sink)>& produce) {
  const std::string tmp = TempName(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
    try {
      produce([&out](const char* data, std::size_t n) {
        if (out) out.write(data, static_cast<std::streamsize>(n));
      });
    } catch (...) {
      out.close();
      std::remove(tmp.c_str());
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw InputError(path + ": write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot rename the finished file into place (" + why + ")");
  }
}

ResultFolder::ResultFolder(std::string dir) : dir_(std::move(dir)) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw InputError(dir_ + ": cannot create the output folder (" + ec.message() + ")");
  // The lock file is the write probe too. The lock is held while this object lives, so
  // writers of the same run (several processes or threads) take turns: each writes its whole
  // result, and the last one's stands, never a mix of two.
  lock_fd_ = open(Path(".forcebench.lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw InputError(dir_ + ": the output folder is not writable (" + std::strerror(errno) + ")");
  while (flock(lock_fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const std::string why = std::strerror(errno);
    close(lock_fd_);
    throw InputError(dir_ + ": cannot lock the output folder (" + why + ")");
  }
  fs::remove(Path("metrics.json"), ec);
  if (fs::exists(Path("metrics.json"))) {
    close(lock_fd_);
    throw InputError(Path("metrics.json") + ": cannot remove the stale result");
  }
}

ResultFolder::~ResultFolder() { close(lock_fd_); }  // closing releases the lock

void ResultFolder::Write(const std::string& file, const std::string& content) const {
  WriteFileAtomic(Path(file), content);
}

void ResultFolder::WriteStreamed(const std::string& file,
                                 const std::function<void(const ByteSink& sink)>& produce) const {
  WriteFileAtomicStreamed(Path(file), produce);
}

}  // namespace fb
