#include "plant/mujoco/model_files.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/data_paths.h"
#include "core/errors.h"
#include "core/text.h"

namespace fb {
std::string ModelsDir() { return DataPath(Data::kModels); }

std::string ReadModelFile(const std::string& file) {
  namespace fs = std::filesystem;
  const std::string dir = ModelsDir();
  if (dir.empty()) throw InputError(file + ": " + DataNotFound(Data::kModels));
  const std::string path = dir + "/" + file;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) throw InputError(path + ": is a folder, not a model file");
  std::ifstream in(path, std::ios::binary);
  if (ec || !in)
    throw InputError(path + ": model file not found (set FORCEBENCH_MODELS to its folder; " +
                     (ec ? ec.message() : std::string(std::strerror(errno))) + ")");
  constexpr std::size_t kMaxBytes = 64u << 20;
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxBytes) throw InputError(path + ": larger than 64 MB; not a model file");
  }
  if (in.bad()) throw InputError(path + ": cannot read the model file");
  if (text.empty()) throw InputError(path + ": the model file is empty");
  return text;
}

std::string MjcfNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string MujocoVersionText() {
  const int v = mj_version();
  return std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." + std::to_string(v % 10);
}

int IntegratorFromName(const std::string& name) {
  if (name == "Euler") return mjINT_EULER;
  if (name == "RK4") return mjINT_RK4;
  if (name == "implicit") return mjINT_IMPLICIT;
  throw std::logic_error("unknown integrator " + name);
}

std::string CheckTimeConstant(const std::string& key, double timeconst_s, double timestep_s,
                              int steps, const std::string& why) {
  const double floor_s = steps * timestep_s;
  if (timeconst_s >= floor_s * (1.0 - 1e-12)) return "";  // 3 × 0.0004 is 0.0012000000000000001
  return key + ": " + NumberText(timeconst_s) + " is below " + std::to_string(steps) +
         " * timestep_s = " + NumberText(floor_s) + " (" + why + ")";
}

}  // namespace fb
