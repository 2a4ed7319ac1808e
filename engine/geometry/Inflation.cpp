// Inflation: circumscribed polygon of the rounded rectangle (see Inflation.hpp).
#include "engine/geometry/Inflation.hpp"

#include <cmath>
#include <numbers>

namespace mrcr {

std::vector<Vec2> inflatedRectangle(const Object& object, double radius, int arc_segments) {
  const double alpha = std::numbers::pi / 2 / arc_segments;
  // A vertex at this distance from the corner makes the polygon's edges tangent to the circle.
  const double vertex_reach = radius / std::cos(alpha / 2);
  const Vec2 axis(std::cos(object.yaw), std::sin(object.yaw));
  const Vec2 normal(-axis.y(), axis.x());
  const double a = object.length / 2, b = object.width / 2;
  // Corners in counter-clockwise order with the direction (angle) where their arc starts.
  const Vec2 local_corners[4] = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
  const double arc_start[4] = {std::numbers::pi, 1.5 * std::numbers::pi, 0.0, 0.5 * std::numbers::pi};
  std::vector<Vec2> polygon;
  polygon.reserve(4 * static_cast<std::size_t>(arc_segments));
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < arc_segments; ++j) {
      const double phi = arc_start[k] + (j + 0.5) * alpha;
      const Vec2 local = local_corners[k] + vertex_reach * Vec2(std::cos(phi), std::sin(phi));
      polygon.emplace_back(object.center + local.x() * axis + local.y() * normal);
    }
  }
  return polygon;
}

}  // namespace mrcr
