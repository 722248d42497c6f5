#include "core/file_text.h"

#include <fstream>
#include <sstream>

namespace fb {

std::string FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace fb
