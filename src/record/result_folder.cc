#include "record/result_folder.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/errors.h"

namespace fb {

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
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
  // Probe: can we create files here?
  const std::string probe = Path(".forcebench-write-probe");
  {
    std::ofstream out(probe);
    if (!out) throw InputError(dir_ + ": the output folder is not writable");
  }
  std::remove(probe.c_str());
  fs::remove(Path("metrics.json"), ec);
  if (fs::exists(Path("metrics.json")))
    throw InputError(Path("metrics.json") + ": cannot remove the stale result");
}

void ResultFolder::Write(const std::string& file, const std::string& content) const {
  WriteFileAtomic(Path(file), content);
}

}  // namespace fb
