#pragma once
/// @file random.hpp
/// A small seeded generator for the simulation's noise (sensors): xoshiro256** seeded by
/// SplitMix64, with uniform and normal (ziggurat) draws written out here, so a seed gives the same
/// numbers with every compiler and standard library.

#include <cmath>
#include <cstdint>
#include <random>

namespace auv {

namespace internal {

/// The tables of Marsaglia and Tsang's ziggurat for the standard normal ("The ziggurat method for
/// generating random variables", J. Stat. Softw. 5(8), 2000): 128 layers of equal area kV under
/// exp(-x^2 / 2), the base layer holding the tail beyond kR. A draw picks a layer and a signed
/// 32-bit abscissa; inside the layer's rectangle (98.8 % of draws) it is returned at once.
struct NormalZiggurat {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;       // start of the tail
  static constexpr double kV = 9.91256303526217e-3;  // area of each layer
  std::uint32_t k[kLayers];                          // |hz| below k[i]: inside the rectangle
  double w[kLayers];                                 // abscissa per unit of hz
  double f[kLayers];                                 // exp(-x_i^2 / 2) at the layers' edges

  NormalZiggurat() {
    const double m1 = 2147483648.0;  // 2^31
    double dn = kR, tn = kR;
    const double q = kV / std::exp(-0.5 * dn * dn);
    k[0] = static_cast<std::uint32_t>((dn / q) * m1);
    k[1] = 0;
    w[0] = q / m1;
    w[kLayers - 1] = dn / m1;
    f[0] = 1.0;
    f[kLayers - 1] = std::exp(-0.5 * dn * dn);
    for (int i = kLayers - 2; i >= 1; --i) {
      dn = std::sqrt(-2.0 * std::log(kV / dn + std::exp(-0.5 * dn * dn)));
      k[i + 1] = static_cast<std::uint32_t>((dn / tn) * m1);
      tn = dn;
      f[i] = std::exp(-0.5 * dn * dn);
      w[i] = dn / m1;
    }
  }
};

inline const NormalZiggurat kNormalZiggurat;

}  // namespace internal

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

  /// Standard normal (the ziggurat of internal::NormalZiggurat: one 64-bit draw, its low 7 bits
  /// the layer and its high 32 bits the signed abscissa, for 98.8 % of draws; the wedges by
  /// rejection against exp(-x^2 / 2), the tail by Marsaglia's exponential method).
  double Normal() {
    const internal::NormalZiggurat& z = internal::kNormalZiggurat;
    const std::uint64_t bits = Next();
    const int i = static_cast<int>(bits & (internal::NormalZiggurat::kLayers - 1));
    const auto hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(bits >> 32));
    const std::uint32_t abs_hz = hz < 0 ? 0u - static_cast<std::uint32_t>(hz) : static_cast<std::uint32_t>(hz);
    if (abs_hz < z.k[i]) return hz * z.w[i];
    return NormalOutsideTheRectangles(i, hz);
  }

 private:
  // the rare draws of Normal() (1.2 %): the wedge of layer i by rejection, the tail beyond kR
  // (layer 0), and the next draws until one is accepted; out of line, so that the fast path
  // stays small
#if defined(__GNUC__)
  __attribute__((noinline, cold))
#endif
  double
  NormalOutsideTheRectangles(int i, std::int32_t hz) {
    const internal::NormalZiggurat& z = internal::kNormalZiggurat;
    for (;;) {
      const double x = hz * z.w[i];
      if (i == 0) {  // the tail beyond kR
        constexpr double r = internal::NormalZiggurat::kR;
        double a, b;
        do {
          a = -std::log(1.0 - Uniform01()) / r;  // 1 - U is in (0, 1]
          b = -std::log(1.0 - Uniform01());
        } while (b + b < a * a);
        return hz > 0 ? r + a : -r - a;
      }
      if (z.f[i] + Uniform01() * (z.f[i - 1] - z.f[i]) < std::exp(-0.5 * x * x)) return x;
      const std::uint64_t bits = Next();
      i = static_cast<int>(bits & (internal::NormalZiggurat::kLayers - 1));
      hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(bits >> 32));
      const std::uint32_t abs_hz = hz < 0 ? 0u - static_cast<std::uint32_t>(hz) : static_cast<std::uint32_t>(hz);
      if (abs_hz < z.k[i]) return hz * z.w[i];
    }
  }

  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

/// Uniform in [0, 1) from the top 53 bits of one draw: the same sequence on every platform (the
/// std:: distributions are implementation-defined). Used for random starts and generated scenarios.
inline double Uniform01(std::mt19937_64* rng) { return static_cast<double>((*rng)() >> 11) * 0x1.0p-53; }

}  // namespace auv
