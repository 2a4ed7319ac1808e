// Inflation: an object grown by the robot radius into a convex polygon that contains the true
// rounded rectangle {x : dist(x, rect) <= radius} (MODEL.md "Collision with objects"; paper
// Sec. V inflates obstacles before building the visibility graph).
// Each quarter-circle around a corner is replaced by `arc_segments` edges of the circumscribed
// regular polygon whose sides are tangent at 0/90/180/270 degrees in the object frame, so the
// straight sides stay exact and every boundary point is at distance >= radius from the rectangle.
#pragma once
#include <vector>

#include "engine/model/Instance.hpp"

namespace mrcr {

// Counter-clockwise vertices, `arc_segments` per corner (4 * arc_segments in all).
std::vector<Vec2> inflatedRectangle(const Object& object, double radius, int arc_segments);

}  // namespace mrcr
