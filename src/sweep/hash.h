// Content hashes for task ids and binary fingerprints: FNV-1a 64 (Fowler, Noll, Vo), fully
// specified, so an id is the same on every machine and with every compiler.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace fb {

inline std::uint64_t Fnv1a64(std::string_view data, std::uint64_t h = 1469598103934665603ull) {
  for (char c : data) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

// 16 lowercase hex digits.
inline std::string HexId(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace fb
