// SHA-256 (FIPS 180-4) of bytes, as the 64 lower-case hex digits `sha256sum` prints: the
// content hash a baseline records of each run's inputs, which a user can recompute by hand.
#pragma once

#include <string>
#include <string_view>

namespace fb {

std::string Sha256Hex(std::string_view data);

}  // namespace fb
