#include "plant/model_files.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"

namespace fb {
namespace {

constexpr const char* kInstalledModels = "share/forcebench/models";

}  // namespace

std::string ModelsDir() {
  const char* env = std::getenv("FORCEBENCH_MODELS");
  if (env && *env) return env;
  // An installed forcebench: <prefix>/bin/forcebench next to <prefix>/share/forcebench/models.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = exe.parent_path().parent_path() / kInstalledModels;
    if (std::filesystem::is_directory(beside, ec)) return beside.string();
  }
  if (std::filesystem::is_directory(FB_INSTALL_PREFIX "/" + std::string(kInstalledModels), ec))
    return FB_INSTALL_PREFIX "/" + std::string(kInstalledModels);
  return FB_MODELS_DIR;
}

std::string ReadModelFile(const std::string& file) {
  const std::string path = ModelsDir() + "/" + file;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": model file not found (set FORCEBENCH_MODELS to its folder)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string MjcfNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

int IntegratorFromName(const std::string& name) {
  if (name == "Euler") return mjINT_EULER;
  if (name == "RK4") return mjINT_RK4;
  if (name == "implicit") return mjINT_IMPLICIT;
  throw std::logic_error("unknown integrator " + name);
}

}  // namespace fb
