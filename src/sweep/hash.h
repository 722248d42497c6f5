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

// FNV-1a 64 over 8-byte little-endian words (the last word zero-padded), then the length:
// eight times fewer multiplications than Fnv1a64, for large inputs (the binary fingerprint).
inline std::uint64_t Fnv1a64Words(std::string_view data) {
  std::uint64_t h = 1469598103934665603ull;
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  const std::size_t n = data.size();
  for (std::size_t i = 0; i < n; i += 8) {
    std::uint64_t w = 0;
    if (i + 8 <= n) {
      for (std::size_t b = 0; b < 8; ++b) w |= std::uint64_t{p[i + b]} << (8 * b);
    } else {
      for (std::size_t b = 0; i + b < n; ++b) w |= std::uint64_t{p[i + b]} << (8 * b);
    }
    h ^= w;
    h *= 1099511628211ull;
  }
  h ^= static_cast<std::uint64_t>(n);
  return h * 1099511628211ull;
}

// 16 lowercase hex digits.
inline std::string HexId(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace fb
