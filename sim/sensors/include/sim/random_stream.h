#pragma once
#include <cstdint>
#include <string_view>

namespace sim {

// A reproducible random stream (xoshiro256**, seeded through splitmix64).
// Its own normal and uniform transforms keep draws bit-identical across
// compilers and standard libraries, which std::*_distribution does not.
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed);

  std::uint64_t next();
  double uniform();  // in [0, 1)
  double normal();   // standard normal (Box-Muller; one draw per call)
  // normal() in two halves, for a caller that may not use the value: the
  // stream advances as normal() would, and box_muller(draw) gives the same
  // value bit for bit, computed only where it is needed (the transcendental
  // functions were most of a stereo frame's noise cost).
  struct NormalDraw {
    double u1, u2;
  };
  NormalDraw normal_draw();
  static double box_muller(const NormalDraw& d);

 private:
  std::uint64_t s_[4];
};

// The seed of the stream named `name` in a run seeded with `run_seed`: one
// stream per sensor, so adding a sensor never changes another's noise.
std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view name);

}  // namespace sim
