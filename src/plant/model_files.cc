#include "plant/model_files.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"

namespace fb {

std::string ModelsDir() {
  const char* env = std::getenv("FORCEBENCH_MODELS");
  return env && *env ? std::string(env) : std::string(FB_MODELS_DIR);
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
