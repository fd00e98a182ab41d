#include "sim/random_stream.h"

#include <cmath>
#include <numbers>

namespace sim {
namespace {

std::uint64_t splitmix64(std::uint64_t* x) {
  std::uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

RandomStream::RandomStream(std::uint64_t seed) {
  for (auto& s : s_) s = splitmix64(&seed);
}

std::uint64_t RandomStream::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double RandomStream::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

RandomStream::NormalDraw RandomStream::normal_draw() {
  // 1 - uniform() is in (0, 1]: the log is finite.
  const double u1 = 1.0 - uniform();
  return {u1, uniform()};
}

double RandomStream::box_muller(const NormalDraw& d) {
  return std::sqrt(-2.0 * std::log(d.u1)) * std::cos(2.0 * std::numbers::pi * d.u2);
}

double RandomStream::normal() { return box_muller(normal_draw()); }

std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a of the name, mixed with the run's seed
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  std::uint64_t x = run_seed ^ h;
  return splitmix64(&x);
}

}  // namespace sim
