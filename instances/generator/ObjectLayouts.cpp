// Scattered and cluttered object layouts (ObjectLayouts.hpp; paper Sec. V, Fig. 7).
#include "instances/generator/ObjectLayouts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "instances/io/ObjectGeometry.hpp"

namespace mrcr {

namespace {

// Positions and sizes are stored in whole millimetres and yaws in 1e-4 rad, so files read well
// and every check is made on exactly the numbers that are written (round(x * k) / k is the
// double nearest the decimal, which nlohmann prints back as that short decimal).
double quantize(double x, double perUnit) { return std::round(x * perUnit) / perUnit; }

// Every object keeps this far (m) from the home, so the robot can always leave it.
constexpr double kHomeKeepOut = 1.0;
constexpr int kTriesPerObject = 4000;

// Draws the shape and yaw of an object centred at (x, y). Draws happen in a fixed sequence
// (never two draws in one argument list, whose evaluation order C++ leaves open).
Object sampleObject(Xoshiro256& rng, int id, double x, double y) {
  Object o;
  o.id = id;
  o.center = Vec2(quantize(x, 1e3), quantize(y, 1e3));
  o.length = quantize(rng.uniform(kMinLength, kMaxLength), 1e3);
  o.width = quantize(rng.uniform(kMinWidth, kMaxWidth), 1e3);
  // A rectangle is symmetric under a half turn: [0, pi) covers every orientation once.
  o.yaw = quantize(rng.uniform(0.0, std::numbers::pi), 1e4);
  return o;
}

double halfDiagonal(const Object& o) { return 0.5 * std::hypot(o.length, o.width); }

// Whether `c` may join `placed`: at least `wallMargin` from every wall, clear of the home, and at
// least `gap` from every placed object.
bool fits(const Instance& room, const std::vector<Object>& placed, const Object& c, double wallMargin, double gap) {
  for (const Vec2& p : c.corners())
    if (p.x() < wallMargin || p.x() > room.width - wallMargin || p.y() < wallMargin ||
        p.y() > room.height - wallMargin)
      return false;
  if (c.distanceTo(room.home(0)) < kHomeKeepOut) return false;
  for (const Object& p : placed) {
    // Bounding circles first: most pairs are far apart, and the exact distance is costlier.
    if ((p.center - c.center).norm() - halfDiagonal(p) - halfDiagonal(c) >= gap) continue;
    if (objectClearance(p, c) < gap) return false;
  }
  return true;
}

}  // namespace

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
      const Object c = sampleObject(rng, id, x, y);
      if ((done = fits(room, placed, c, clearance, clearance))) placed.push_back(c);
    }
    if (!done) return std::nullopt;
  }
  return placed;
}

namespace {

// Cluttered rooms are piles of about this many objects: enough that a pile has an inside.
constexpr int kObjectsPerPile = 15;
// Gap between objects of a pile: far below a robot's diameter, so a robot cannot slip between
// neighbours, yet large enough that the inflated obstacles of the motion oracle stay disjoint.
constexpr double kPileGap = 0.03;
// Candidates for the k-th object of a pile are drawn from a disc kPileSpread times the radius
// of a disc covered at density kPileFill by k objects of mean area; when none fits (the pile
// jammed), the disc widens.
constexpr double kPileFill = 0.5;
constexpr double kPileSpread = 1.2;
constexpr double kWidening = 1.25;
constexpr int kMaxWidenings = 8;
constexpr int kCandidatesPerObject = 300;
// Piles stand in the far part of the room (away from the south exit): blocked objects are then
// also far objects, as in the paper's Fig. 7 (left).
constexpr double kPileRegionLow = 0.8, kPileRegionHigh = 0.95;  // share of the height
constexpr double kPileRegionSide = 0.15;                         // share of the width kept free
// Three or more piles (n > 30) do not fit side by side in that band: each pile beyond the second
// lowers its bottom edge by this share of the height, down to kPileRegionLowest. One or two piles
// (every instance of instances/paper) keep the band above.
constexpr double kPileRegionDrop = 0.15, kPileRegionLowest = 0.3;

// By rejection from the square rather than by angle and radius: only exact IEEE arithmetic, so
// the sampled positions do not depend on a platform's sin and cos.
Vec2 uniformInUnitDisc(Xoshiro256& rng) {
  for (;;) {
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    if (x * x + y * y <= 1.0) return {x, y};
  }
}

double pileRadius(int objects) {
  const double meanArea = 0.25 * (kMinLength + kMaxLength) * (kMinWidth + kMaxWidth);
  return std::sqrt(objects * meanArea / (kPileFill * std::numbers::pi));
}

// Centres for piles of the given sizes, far enough apart that a robot passes between piles.
std::optional<std::vector<Vec2>> samplePileCentres(const Instance& room, const std::vector<int>& sizes, Xoshiro256& rng) {
  std::vector<Vec2> centres;
  const double extra = static_cast<double>(std::max<std::size_t>(sizes.size(), 2) - 2);
  const double low = std::max(kPileRegionLowest, kPileRegionLow - kPileRegionDrop * extra);
  for (std::size_t p = 0; p < sizes.size(); ++p) {
    bool done = false;
    for (int t = 0; t < kTriesPerObject && !done; ++t) {
      const double x = rng.uniform(kPileRegionSide * room.width, (1 - kPileRegionSide) * room.width);
      const double y = rng.uniform(low * room.height, kPileRegionHigh * room.height);
      const Vec2 c(x, y);
      done = true;
      for (std::size_t q = 0; q < centres.size() && done; ++q)
        done = (c - centres[q]).norm() >= pileRadius(sizes[p]) + pileRadius(sizes[q]) +
                                              kMaxLength + 2 * room.robot.radius;
      if (done) centres.push_back(c);
    }
    if (!done) return std::nullopt;
  }
  return centres;
}

}  // namespace

std::optional<std::vector<Object>> sampleClutteredLayout(const Instance& room, int n, Xoshiro256& rng) {
  const int piles = (n + kObjectsPerPile - 1) / kObjectsPerPile;
  std::vector<int> sizes(piles, n / piles);
  for (int p = 0; p < n % piles; ++p) ++sizes[p];
  const auto centres = samplePileCentres(room, sizes, rng);
  if (!centres) return std::nullopt;

  std::vector<Object> placed;
  for (int p = 0; p < piles; ++p) {
    const Vec2 centre = (*centres)[p];
    for (int k = 0; k < sizes[p]; ++k) {
      // Of many candidates that fit, keep the one nearest the pile's centre: piles grow from the
      // inside out, tight, with gaps narrower than a robot between neighbours.
      std::optional<Object> best;
      double radius = kPileSpread * pileRadius(k + 1);
      for (int widening = 0; widening < kMaxWidenings && !best; ++widening, radius *= kWidening) {
        int found = 0;
        for (int t = 0; t < kTriesPerObject && found < kCandidatesPerObject; ++t) {
          const Vec2 at = centre + radius * uniformInUnitDisc(rng);
          const Object c = sampleObject(rng, static_cast<int>(placed.size()), at.x(), at.y());
          if (!fits(room, placed, c, kPileGap, kPileGap)) continue;
          ++found;
          if (!best || (c.center - centre).squaredNorm() < (best->center - centre).squaredNorm()) best = c;
        }
      }
      if (!best) return std::nullopt;
      placed.push_back(*best);
    }
  }
  return placed;
}

}  // namespace mrcr
