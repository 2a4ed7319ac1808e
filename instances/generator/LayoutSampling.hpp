// LayoutSampling: the pieces every object layout of the generator shares (paper Sec. V, Fig. 7):
// the ranges object shapes are drawn from, one object's draw, the placement test and a uniform
// point in a disc. All of it runs on Xoshiro256 and exact IEEE arithmetic (no std distributions,
// no sin or cos of drawn values), so a seed gives the same bytes on every machine.
#pragma once
#include <vector>

#include "engine/model/Instance.hpp"
#include "instances/generator/Xoshiro256.hpp"

namespace mrcr {

// Where an object's side lengths are drawn from (metres). With `thin_share` > 0 the draw is a
// mixture: that share of the objects are long thin bars (length in [thin_length_min,
// thin_length_max], width in [thin_width_min, thin_width_max]) and the rest boxes ([length_min,
// length_max] x [width_min, width_max]). A bar reaches past its neighbours in a pile, which is
// what makes chains "o1 behind o2 behind o3" (paper Fig. 3) more than one box deep.
struct ShapeRange {
  double length_min, length_max;
  double width_min, width_max;
  double thin_share = 0;
  double thin_length_min = 0, thin_length_max = 0;
  double thin_width_min = 0, thin_width_max = 0;

  // Mean area of a drawn object (the mixture's), used to size piles before drawing them.
  double meanArea() const;
};

// Kind `pile` (the cluttered layout of earlier releases, kept byte for byte): boxes 0.3-0.8 x
// 0.15-0.4 m, no bars.
inline constexpr ShapeRange kPileShapes{0.3, 0.8, 0.15, 0.4};
// Kinds `cluttered` and `scattered`: boxes 0.2-0.8 x 0.12-0.5 m, and one object in four a bar
// 1.0-2.0 x 0.08-0.15 m (longer than a robot's diameter plus a box: a bar at a pile's rim
// shields the boxes behind it along its whole length).
inline constexpr ShapeRange kRoomShapes{0.2, 0.8, 0.12, 0.5, 0.25, 1.0, 2.0, 0.08, 0.15};

// Every object keeps this far (m) from the home, so the robot can always leave it.
inline constexpr double kHomeKeepOut = 1.0;
// Candidate positions a sampler draws for one object (or pile centre) before it gives up.
inline constexpr int kTriesPerObject = 4000;

// round(x * perUnit) / perUnit: positions and sizes are stored in whole millimetres and yaws in
// 1e-4 rad, so files read well and every check is made on exactly the numbers that are written
// (the double nearest the decimal, which nlohmann prints back as that short decimal).
double quantize(double x, double perUnit);

// Draws the shape and yaw of an object centred at (x, y). Draws happen in a fixed sequence
// (never two draws in one argument list, whose evaluation order C++ leaves open).
Object sampleObject(Xoshiro256& rng, const ShapeRange& shapes, int id, double x, double y);

// Whether `c` may join `placed`: at least `wallMargin` from every wall, clear of the home, at
// least `gap` from every placed object, and at least max(gap, 2 r + 0.1) from every static
// obstacle of `room` (none unless --obstacles, so the layouts without them are unchanged).
bool fitsLayout(const Instance& room, const std::vector<Object>& placed, const Object& c, double wallMargin,
                double gap);

// By rejection from the square rather than by angle and radius: only exact IEEE arithmetic, so
// the sampled positions do not depend on a platform's sin and cos.
Vec2 uniformInUnitDisc(Xoshiro256& rng);

}  // namespace mrcr
