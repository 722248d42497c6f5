#include "record/output_check.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "core/errors.h"

namespace fb {
namespace {

namespace fs = std::filesystem;

// The folder an output will be created in: the output folder itself when it exists, else its
// nearest existing parent.
struct Anchor {
  std::string path;
  bool is_target = false;  // the output folder exists already
  dev_t dev = 0;           // its file system
};

std::string Head(const PlannedOutput& o) {
  return o.dir + ": the output folder" + (o.owner.empty() ? "" : " of " + o.owner);
}

Anchor FindAnchor(const PlannedOutput& o) {
  fs::path path(o.dir);
  for (;;) {
    const std::string p = path.empty() ? "." : path.string();
    struct stat st = {};
    if (stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode))
        throw InputError(Head(o) + " cannot be created: " + p + " is a file, not a folder");
      return Anchor{p, path == fs::path(o.dir), st.st_dev};
    }
    const int err = errno;
    // ENOENT: not there yet; ENOTDIR: a component is a file (found further up).
    if (err != ENOENT && err != ENOTDIR)
      throw InputError(Head(o) + " cannot be created: " + p + ": " + std::strerror(err));
    const fs::path parent = path.parent_path();
    if (parent == path || path.empty())
      throw InputError(Head(o) + " cannot be created: no part of the path exists");
    path = parent;
  }
}

std::string ProbeName(const std::string& dir) {
  static std::atomic<unsigned long> counter{0};
  return dir + "/.forcebench-probe." + std::to_string(getpid()) + "." + std::to_string(++counter);
}

// "" when a folder can be made in anchor (a new output folder) or a file written in it (an
// existing one); else why not.
std::string Probe(const Anchor& a) {
  const std::string probe = ProbeName(a.path);
  if (!a.is_target) {
    if (mkdir(probe.c_str(), 0700) != 0) return std::strerror(errno);
    rmdir(probe.c_str());
    return "";
  }
  const int fd = open(probe.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0600);
  if (fd < 0) return std::strerror(errno);
  close(fd);
  unlink(probe.c_str());
  // The folder's lock, when an earlier run left it, must open as ResultFolder opens it.
  const std::string lock = a.path + "/.forcebench.lock";
  if (access(lock.c_str(), F_OK) == 0) {
    const int lfd = open(lock.c_str(), O_RDWR | O_CLOEXEC);
    if (lfd < 0)
      return "its lock file " + lock + " cannot be opened (" + std::strerror(errno) + ")";
    close(lfd);
  }
  return "";
}

}  // namespace

std::string ByteText(double bytes) {
  static const char* kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 999.5 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  char buf[32];
  if (u == 0)
    std::snprintf(buf, sizeof(buf), "%.0f B", bytes);
  else
    std::snprintf(buf, sizeof(buf), "%.3g %s", bytes, kUnits[u]);
  return buf;
}

void CheckOutputFolders(const std::vector<PlannedOutput>& outs) {
  std::map<std::string, std::string> probed;  // anchor -> why it cannot be written ("" ok)
  for (const PlannedOutput& o : outs) {
    const Anchor a = FindAnchor(o);
    auto it = probed.find(a.path + (a.is_target ? "/" : ""));
    if (it == probed.end()) it = probed.emplace(a.path + (a.is_target ? "/" : ""), Probe(a)).first;
    if (it->second.empty()) continue;
    if (a.is_target) throw InputError(Head(o) + " cannot be written: " + it->second);
    throw InputError(Head(o) + " cannot be created in " + a.path + ": " + it->second);
  }
}

void CheckFreeSpace(const std::vector<PlannedOutput>& outs) {
  struct Use {
    std::string anchor;
    double total = 0;
    int count = 0;
    const PlannedOutput* largest = nullptr;
  };
  std::map<dev_t, Use> by_fs;
  for (const PlannedOutput& o : outs) {
    const Anchor a = FindAnchor(o);
    Use& u = by_fs[a.dev];
    if (u.anchor.empty()) u.anchor = a.path;
    u.total += o.bytes;
    ++u.count;
    if (u.largest == nullptr || o.bytes > u.largest->bytes) u.largest = &o;
  }
  for (const auto& [dev, u] : by_fs) {
    struct statvfs vfs = {};
    if (statvfs(u.anchor.c_str(), &vfs) != 0) continue;  // cannot tell: the writes will say
    const double free_bytes = static_cast<double>(vfs.f_bavail) * static_cast<double>(vfs.f_frsize);
    if (u.total <= free_bytes) continue;
    const PlannedOutput& big = *u.largest;
    const std::string what =
        u.count == 1
            ? big.owner + " would write about " + ByteText(u.total) + " (" + big.detail + ")"
            : std::to_string(u.count) + " output folders would take about " + ByteText(u.total) +
                  " (the largest, " + big.owner + ", " + ByteText(big.bytes) + ": " + big.detail +
                  ")";
    throw InputError(big.dir + ": not enough free disk space: " + what +
                     ", but the file system of " + u.anchor + " has " + ByteText(free_bytes) +
                     " free");
  }
}

}  // namespace fb
