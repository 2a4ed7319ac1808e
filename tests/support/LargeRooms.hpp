// Large rooms for tests beyond the old 256-object cap: `n` boxes on a square grid of 2 m cells
// (a robot passes between any two), with sizes and yaws from a fixed LCG, in a room just big
// enough, exit at the middle of the south wall. Built directly, not by the generator, so that a
// test at n = 2000 takes no motion-oracle feasibility check (and does not depend on it).
#pragma once
#include <cmath>
#include <cstdint>

#include "tests/support/Rooms.hpp"

namespace mrcr::test {

inline Instance gridRoom(int n, std::uint64_t seed) {
  const int side = static_cast<int>(std::ceil(std::sqrt(double(n))));
  const double cell = 2.0, size = cell * side + 2.0;
  Instance in = emptyRoom(size, size);
  in.name = "grid-" + std::to_string(n) + "-" + std::to_string(seed);
  std::uint64_t state = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(state >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < n; ++i) {
    const int column = i % side, row = i / side;  // the grid cell, row by row
    const double x = 2.0 + cell * column, y = 2.5 + cell * row;
    addBox(in, x, y, uniform(0.3, 0.8), uniform(0.15, 0.35), uniform(0, M_PI));
  }
  return in;
}

}  // namespace mrcr::test
