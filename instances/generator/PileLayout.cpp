// Kind `pile`: the cluttered layout of earlier releases (ObjectLayouts.hpp; paper Sec. V,
// Fig. 7 left). Kept byte for byte, so do not change a constant or the order of a draw here:
// tests/data/ holds files it wrote before it was renamed, and tests/test_generator.cpp compares.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "instances/generator/LayoutSampling.hpp"
#include "instances/generator/ObjectLayouts.hpp"

namespace mrcr {

namespace {

// Cluttered rooms are piles of about this many objects: enough that a pile has an inside.
constexpr int kObjectsPerPile = 15;
// Gap between objects of a pile: far below a robot's diameter, so a robot cannot slip between
// neighbours, yet large enough that the inflated obstacles of the motion oracle stay disjoint.
constexpr double kPileGap = 0.03;
// Candidates for the k-th object of a pile are drawn from a disc kEarlierPileSpread times the radius
// of a disc covered at density kEarlierPileFill by k objects of mean area; when none fits (the pile
// jammed), the disc widens.
constexpr double kEarlierPileFill = 0.5;
constexpr double kEarlierPileSpread = 1.2;
constexpr double kEarlierWidening = 1.25;
constexpr int kEarlierMaxWidenings = 8;
constexpr int kCandidatesPerObject = 300;
// Piles stand in the far part of the room (away from the south exit): blocked objects are then
// also far objects, as in the paper's Fig. 7 (left).
constexpr double kPileRegionLow = 0.8, kPileRegionHigh = 0.95;  // share of the height
constexpr double kPileRegionSide = 0.15;                        // share of the width kept free
// Three or more piles (n > 30) do not fit side by side in that band: each pile beyond the second
// lowers its bottom edge by this share of the height, down to kPileRegionLowest. One or two piles
// (every instance of instances/paper) keep the band above.
constexpr double kPileRegionDrop = 0.15, kPileRegionLowest = 0.3;

double pileRadius(int objects) {
  const double meanArea = kPileShapes.meanArea();
  return std::sqrt(objects * meanArea / (kEarlierPileFill * std::numbers::pi));
}

// Centres for piles of the given sizes, far enough apart that a robot passes between piles.
std::optional<std::vector<Vec2>> samplePileCentres(const Instance& room, const std::vector<int>& sizes,
                                                   Xoshiro256& rng) {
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
        done = (c - centres[q]).norm() >=
               pileRadius(sizes[p]) + pileRadius(sizes[q]) + kPileShapes.length_max + 2 * room.robot.radius;
      if (done) centres.push_back(c);
    }
    if (!done) return std::nullopt;
  }
  return centres;
}

}  // namespace

std::optional<std::vector<Object>> samplePileLayout(const Instance& room, int n, Xoshiro256& rng) {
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
      double radius = kEarlierPileSpread * pileRadius(k + 1);
      for (int widening = 0; widening < kEarlierMaxWidenings && !best; ++widening, radius *= kEarlierWidening) {
        int found = 0;
        for (int t = 0; t < kTriesPerObject && found < kCandidatesPerObject; ++t) {
          const Vec2 at = centre + radius * uniformInUnitDisc(rng);
          const Object c = sampleObject(rng, kPileShapes, static_cast<int>(placed.size()), at.x(), at.y());
          if (!fitsLayout(room, placed, c, kPileGap, kPileGap)) continue;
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
