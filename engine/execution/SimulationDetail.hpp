// Internal to the Simulation (Simulation.cpp, SimulationWaits.cpp): constants and the seeded
// perturbation they share.
#pragma once
#include <cstdint>

namespace mrcr::detail {

// Times within this of a grid instant count as that instant (steps are multiples of dt).
constexpr double kTimeSlack = 1e-9;

// A deterministic value in [0, 1) from (seed, robot, step): SplitMix64 of their mix. Independent
// of the order in which robots are processed.
inline double hashUniform(std::uint64_t seed, std::uint64_t robot, std::uint64_t step, std::uint64_t salt) {
  std::uint64_t z =
      seed * 0x9E3779B97F4A7C15ULL ^ (robot + 1) * 0xBF58476D1CE4E5B9ULL ^ (step + 1) * 0x94D049BB133111EBULL ^ salt;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return double(z >> 11) * 0x1.0p-53;
}

}  // namespace mrcr::detail
