// Random small rooms for tests: n boxes with random size and yaw, rejection-sampled so that no two
// come closer than `gap` (their bounding circles), in the default 10 x 10 room. Not the
// generator's algorithm (tests must not depend on it); a fixed LCG keeps them reproducible.
#pragma once
#include <cmath>
#include <cstdint>

#include "tests/support/Rooms.hpp"

namespace mrcr::test {

inline Instance randomRoom(int n, std::uint64_t seed, double gap = 0.05, double xmin = 1, double ymin = 1.5,
                           double xmax = 9, double ymax = 9) {
  std::uint64_t state = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(state >> 11) * 0x1.0p-53;
  };
  Instance in = emptyRoom();
  in.name = "random-" + std::to_string(n) + "-" + std::to_string(seed);
  while (in.size() < n) {
    const double x = uniform(xmin, xmax), y = uniform(ymin, ymax);
    const double len = uniform(0.3, 0.8), wid = uniform(0.15, 0.35), yaw = uniform(0, M_PI);
    const double rad = 0.5 * std::hypot(len, wid);
    bool ok = true;
    for (const auto& o : in.objects)
      ok &= (o.center - Vec2(x, y)).norm() > rad + 0.5 * std::hypot(o.length, o.width) + gap;
    if (ok) addBox(in, x, y, len, wid, yaw);
  }
  return in;
}

}  // namespace mrcr::test
