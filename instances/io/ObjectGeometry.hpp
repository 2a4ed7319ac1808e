// Pairwise geometry of objects (MODEL.md "Instance": objects lie inside the workspace and no two
// overlap), computed with Boost.Geometry on the objects' rectangles.
#pragma once
#include "engine/model/Instance.hpp"

namespace mrcr {

// Overlap means the interiors intersect. Touching (a shared edge or corner) is not overlap, and
// neither is an intersection thinner than floating-point noise: rectangles that touch on paper
// can come out 1e-16 m apart either way once their corners are computed from centre, size and yaw.
inline constexpr double kOverlapAreaTolerance = 1e-10;  // m^2, a 10 um x 10 um square
bool objectsOverlap(const Object& a, const Object& b);

// Euclidean distance between the two rectangles (0 when they touch or overlap).
double objectClearance(const Object& a, const Object& b);

// objectClearance(a, b) < threshold, the same answer for every pair, at a fraction of the cost:
// the generator asks it for every pair of nearby objects it places. The distance is computed by
// hand (a separating axis, then the 32 vertex-to-edge distances); only a pair whose distance lies
// within 1e-9 m of the threshold, where the two computations' rounding could disagree, is
// answered by Boost.Geometry's distance.
bool clearanceBelow(const Object& a, const Object& b, double threshold);

// Tolerance (m) on the workspace bounds, again for corners computed from centre, size and yaw.
inline constexpr double kBoundsTolerance = 1e-9;
bool insideWorkspace(const Object& o, double width, double height);

}  // namespace mrcr
