#pragma once
/// @file random.hpp
/// A small seeded generator for the simulation's noise (sensors): xoshiro256** seeded by
/// SplitMix64, with uniform and Box-Muller normal draws written out here, so a seed gives the same
/// numbers with every compiler and standard library.

#include <cmath>
#include <cstdint>

namespace auv {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) { Seed(seed); }

  void Seed(std::uint64_t seed) {
    for (std::uint64_t& s : s_) {
      seed += 0x9e3779b97f4a7c15ULL;  // SplitMix64
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      s = z ^ (z >> 31);
    }
    has_spare_ = false;
  }

  /// CAUTION: hot loop. 64 random bits (xoshiro256**).
  std::uint64_t Next() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  /// Uniform on [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

  /// Standard normal (Marsaglia's polar method: a uniform point of the unit disc gives two
  /// independent draws from one log and one square root, no sine or cosine; the second draw of each
  /// pair is kept for the next call).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double a, b, s;
    do {
      a = 2.0 * Uniform01() - 1.0;
      b = 2.0 * Uniform01() - 1.0;
      s = a * a + b * b;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = b * factor;
    has_spare_ = true;
    return a * factor;
  }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
  double spare_{0.0};
  bool has_spare_{false};
};

}  // namespace auv
