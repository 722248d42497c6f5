// Seeded random streams owned by a run. No global state: every consumer holds its own stream,
// derived from the run seed and a stream name, so adding a consumer never shifts another's draws.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

namespace fb {

// SplitMix64 (Steele, Lea, Flood 2014): tiny, fast, fully specified, so a seed gives the same
// sequence with every compiler and standard library (std::normal_distribution does not).
class RngStream {
 public:
  RngStream() = default;
  RngStream(std::uint64_t seed, std::string_view stream_name) { Reseed(seed, stream_name); }

  void Reseed(std::uint64_t seed, std::string_view stream_name) {
    // FNV-1a of the stream name, mixed with the seed.
    std::uint64_t h = 1469598103934665603ull;
    for (char c : stream_name) {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ull;
    }
    state_ = seed ^ (h * 0x9E3779B97F4A7C15ull);
    has_spare_ = false;
  }

  std::uint64_t NextU64() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  // Uniform in the open interval (0, 1).
  double Uniform() { return (static_cast<double>(NextU64() >> 11) + 0.5) * 0x1.0p-53; }

  // Standard normal by the Box–Muller transform (the spare value is kept for the next call).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(Uniform()));
    const double phi = 2.0 * M_PI * Uniform();
    spare_ = r * std::sin(phi);
    has_spare_ = true;
    return r * std::cos(phi);
  }

 private:
  std::uint64_t state_ = 0;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace fb
