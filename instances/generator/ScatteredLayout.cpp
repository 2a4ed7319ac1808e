// The scattered layout (ObjectLayouts.hpp; paper Sec. V, Fig. 7 right).
#include "instances/generator/LayoutSampling.hpp"
#include "instances/generator/ObjectLayouts.hpp"

namespace mrcr {

std::optional<std::vector<Object>> sampleScatteredLayout(const Instance& room, int n, Xoshiro256& rng) {
  // A robot (diameter 2r) fits between any two objects and between any object and a wall, so
  // every object can be approached from all sides: "isolated from each other" (paper Sec. II-A).
  const double clearance = 2 * room.robot.radius + 0.1;
  std::vector<Object> placed;
  for (int id = 0; id < n; ++id) {
    bool done = false;
    for (int t = 0; t < kTriesPerObject && !done; ++t) {
      const double x = rng.uniform(0.0, room.width);
      const double y = rng.uniform(0.0, room.height);
      const Object c = sampleObject(rng, kRoomShapes, id, x, y);
      if ((done = fitsLayout(room, placed, c, clearance, clearance))) placed.push_back(c);
    }
    if (!done) return std::nullopt;
  }
  return placed;
}

}  // namespace mrcr
