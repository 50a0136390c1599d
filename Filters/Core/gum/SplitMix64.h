// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SplitMix64.h
 * @brief splitmix64 (Steele, Lea, Flood 2014), the core's seeded random numbers: tiny, fast and
 * identical on every platform (the generators' jitter, the edge collapse's multiple choice).
 */
#ifndef gum_SplitMix64_h
#define gum_SplitMix64_h

#include <cstdint>

namespace gum
{

class SplitMix64
{
public:
  explicit SplitMix64(std::uint64_t seed = 0) : State(seed) {}
  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [-1, 1): 53 random bits, exact in double.
  double NextSigned() { return double(this->Next() >> 11) * (2.0 / 9007199254740992.0) - 1.0; }

private:
  std::uint64_t State;
};

} // namespace gum

#endif
