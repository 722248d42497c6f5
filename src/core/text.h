// Numbers as text for messages: the shortest form at a given precision ("0.444", "1e+07", "inf").
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace fb {

inline std::string NumberText(double v, int precision = 6) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

}  // namespace fb
