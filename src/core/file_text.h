// The whole content of a file as bytes.
#pragma once

#include <string>

namespace fb {

// The bytes of the file at path; empty when it does not exist or cannot be read.
std::string FileText(const std::string& path);

}  // namespace fb
