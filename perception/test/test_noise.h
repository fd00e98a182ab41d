#pragma once
#include <cmath>
#include <cstdint>
#include <numbers>

namespace perception::test {

// Deterministic pseudo-noise for synthetic clouds (splitmix64), the same on
// every platform.
class Noise {
 public:
  explicit Noise(std::uint64_t seed) : state_(seed) {}
  double uniform() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  double symmetric(double amplitude) { return amplitude * (2.0 * uniform() - 1.0); }
  double gaussian(double sigma) {  // Box-Muller
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace perception::test
