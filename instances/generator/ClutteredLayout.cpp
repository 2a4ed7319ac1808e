// Kind `cluttered` (ObjectLayouts.hpp; paper Sec. V, Fig. 7 left): one to three piles whose
// number, sizes, tightness and places are drawn per seed, so that rooms of one n differ in what a
// trip costs and in how deep the blocking goes; that spread is what lets the experiments of the
// paper's Sec. VI tell planners apart (rooms that are all alike make every trip cost the same).
//
// Small rooms (n < 10) follow rule 0 only; larger rooms rules 1-5 (whose draws rule 0 leaves
// untouched: rooms of n >= 10 are the same bytes as before rule 0).
//  0. Small rooms: piles of under ten objects have hardly an inside (little to block), and with
//     two robots an odd count of trips that all cost alike cannot be split evenly (n = 5: three
//     trips against two), which made the means of Fig. 8 saw-tooth with n. So a small room is
//     spread in depth: one object stands alone by one of the two far corners (drawn; within
//     2.5 m of it and a robot's diameter + 0.1 m from every wall and object, so it blocks nothing),
//     and the other n - 1 form two piles of at least 2 objects each (one pile when n - 1 < 4),
//     the objects beyond 2 + 2 split by a uniform draw, each pile with its gap and compactness
//     as in rule 3; a drawn one of the two takes its centre in the near half of the reachable
//     depths (from its estimated radius + 1.2 m to the farthest centre 0.5 m from the walls) and
//     the other in the far half. Trips then cost about 15 s near and 25-30 s far.
//     Measured (10 seeds, A*, k = 2, narrow exit): the Fig. 8 means of n = 5..10 step by less
//     than 0.015 (they stepped by up to 0.042 with piles only). Greedy's means still step by up
//     to 0.057 (n = 5 to 6), and by 0.051 in scattered rooms, whose trips spread most: there the
//     saw-tooth is the planner's (the cheapest trip first leaves one robot the last trip alone).
//     Greedy's makespan - T1 / 2 is 0.50-0.59 of a mean trip at every odd n from 5 to 15 and
//     0.29-0.37 at every even n, in cluttered and scattered rooms alike (A*: 0.13-0.23), so its
//     step is about 0.2 / n whatever the rooms: 0.04 at n = 5, below 0.02 only from n = 10 on.
// The drawing rules of rooms with n >= 10, in the order of the draws:
//  1. Pile count: 1 with probability 1/2, 2 with 1/3, 3 with 1/6 (a pile needs many objects to
//     have an inside, so few large piles are what gives long blocking chains), clamped to
//     [lo, hi]: lo = ceil(n / 20) (no pile holds more than about 20 objects), hi = max(lo,
//     min(3, floor(n / 5))) (a pile has at least 5 objects). So n = 10..14 gives one or two
//     piles, 15 and more one to three (and more than three only beyond n = 60).
//  2. Objects per pile: each pile gets min(5, n / piles), every further object joins a pile drawn
//     uniformly, so the piles of one room differ in size.
//  3. Per pile, its gap between neighbours, uniform in [0.03, 0.12] m (far below a robot's
//     diameter 2 r = 0.6, so a robot never slips between neighbours: a pile stays a pile), and its
//     compactness: the number of fitting candidates of which the one nearest the centre is kept,
//     uniform in [100, 300] (300: grown tight from the inside out; 100: a more ragged rim).
//  4. Pile centres: anywhere on the floor at least 0.5 m from each wall (so a pile may press
//     against a wall or sit in a corner, or stand in the middle), at least the pile's estimated
//     radius + 1.2 m from the home (the exit is never buried), with the distance from the home
//     uniform rather than the area (near-exit piles as common as far ones), and far enough from
//     the other piles that a robot passes between them.
//  5. Objects, pile after pile: shapes from kRoomShapes (boxes and one in four a long thin bar),
//     positions grown as in kind `pile` (nearest the centre of the candidates that fit, the
//     candidate disc widening when the pile jams).
// Measured over instances/paper (README there): at n = 15 about 29% of the objects are blocked
// at the start and chains reach depth 3; the mean trip cost varies by a cv of about 0.18 across
// seeds (0.014 for kind `pile`).
// What these rules cannot vary: the k = 2 optimality ratio of an optimal planner at n = 15 (A*:
// 0.513 with sd 0.004 over the ten seeds). With the narrow exit (capacity 1) the two robots' last
// drops cannot overlap, so a makespan is about (T1 + drop_time) / 2 at least: a floor of
// 0.5 + 2.5 s / T1, about 0.506-0.510 here. A* sits exactly on that floor in every scattered room
// of n = 15 (makespan - T1 / 2 = 2.5 s in all ten), and with the wide exit three of the ten
// cluttered rooms reach 0.500. Above the floor there is only what an even split of the trips
// misses, under half a trip and only in rooms whose trips all cost alike (a far single pile:
// 7.7 s, ratio 0.519), and the idling that blocking forces, one pick_time at most per chain, since
// with lookahead a waiting robot arrives as the blocker is lifted and two robots go down a chain
// half a trip apart. Far and near piles, loose objects by the far corners and rooms of one far
// pile or of several near piles were tried: the sd stayed at 0.0004-0.0045, and the cv of the mean
// trip fell as the rooms grew alike. Nor does a far wider range of pile spreads (ten seeds at
// n = 15, A* at k = 2, narrow exit): one tight pile (gap 0.03 m, 300 candidates, as kind `pile`)
// by the exit gives 0.5163 ± 0.0019, one far from it 0.5171 ± 0.0020; loose piles (candidate disc
// up to 3 times wider, 1-300 candidates, gaps up to 0.3 m) 0.5088 ± 0.0017; each pile tight or
// loose with even odds 0.5109 ± 0.0039 (cv of the mean trip 0.176). Tight piles do not reach the
// odd-n split (8 of 15 equal trips, 0.533): the depths of a pile of 15 spread its trips (sd
// 1.6-2.6 s in a room, mean 16-25 s) well past the factor 8 / 7 between the dearest and the
// cheapest trip below which 15 trips have no even split. Over those 40 rooms
// and the ten above the ratio lies in [0.507, 0.522], so even five rooms at each end would give
// an sd of 0.0076.
// Nor do real blocking chains (paper Fig. 3): with lookahead a chain costs a waiting robot one
// pick_time at most and two robots go down it half a trip apart; what a chain can do is force an
// order of lifts, and A* evens the split out with the objects the chain leaves free. Prototypes
// (ten seeds at n = 15, A* / greedy at k = 2, narrow exit; the room of n - b objects by these
// rules, then b bars 1.5-3.0 x 0.08-0.15 m laid across a pile, each the fitting one of 3000
// candidates beside a drawn object that comes within 0.4 m of the most objects): b = 2: A* 0.512
// ± 0.003, greedy 0.532 (42% blocked, chains to depth 3); b = 4: 0.513 ± 0.003, 0.533 (49%,
// depth 4); b drawn from {0, 0, 1, 3, 5, 7}: 0.512 ± 0.004, 0.533; a stair of 8 bars (1.0-2.45 m,
// each 0.2 m longer than the one inside it) stacked against the wall in a far corner: 0.507 ±
// 0.0003 (the stair opens towards the wall: depth 3); 0-8 such bars drawn: 0.511 ± 0.005. Only
// a chain walled by what cannot be lifted forces its order on most trips: boxes 0.64 x 0.3 m
// lying across a 0.7 m channel between the west wall and a static wall, with m of the 15 objects
// in it and the rest loose, give m = 10: 0.506-0.507, 12: 0.508-0.511, 13: 0.513-0.520, 14:
// 0.519-0.527, 15: 0.533 (the odd-n split, greedy the same). Objects alone cannot build that wall:
// bars as the channel's side are lifted first and open it from the side (chains of depth 1-3,
// 0.509-0.511). Unblocked rooms whose trips all cost alike come next: 15 boxes in one row along
// the far wall (trips 27.7-29.2 s) give 0.526, two rows 0.525, three 0.520, kind `pile` 0.517-0.519.
// With the other rooms at about 0.508, an sd of 0.01 over ten seeds takes two or more rooms of
// ten at 0.533 (nearly one walled chain); rooms at 0.526 (a single row) give 0.0095 at most, with
// five of ten: rooms that are all one structure, not the varied piles these rules draw.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "instances/generator/LayoutSampling.hpp"
#include "instances/generator/ObjectLayouts.hpp"

namespace mrcr {

namespace {

constexpr int kMaxPiles = 3;
constexpr int kMinObjectsPerPile = 5;
constexpr int kMaxObjectsPerPile = 20;
constexpr double kMinGap = 0.03, kMaxGap = 0.12;  // m; 0.03 keeps inflated obstacles disjoint
constexpr int kMinCandidates = 100, kMaxCandidates = 300;
constexpr double kCentreWallMargin = 0.5;  // m
constexpr double kExitLane = 1.2;          // m between the home and a pile's estimated rim
// Density at which a pile's objects (with their gaps) cover its estimated disc, and the factors
// of the candidate disc, as in kind `pile`.
constexpr double kPileFill = 0.5;
constexpr double kPileSpread = 1.2;
constexpr double kWidening = 1.25;
constexpr int kMaxWidenings = 8;
// Small rooms (rule 0 of the header).
constexpr int kSmallRoom = 10;  // n below this is a small room
constexpr int kMinInSmallPile = 2;
constexpr double kCornerReach = 2.5;  // m: how close to its far corner the loose object is

struct PileSpec {
  int objects = 0;
  double gap = kMinGap;
  int candidates = kMaxCandidates;
  Vec2 centre{0, 0};
};

int uniformInt(Xoshiro256& rng, int lo, int hi) {
  return lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo) + 1));
}

// Radius of the disc that `objects` objects of mean size, each padded by `gap`, cover at density
// kPileFill.
double pileRadius(int objects, double gap) {
  const double side = std::sqrt(kRoomShapes.meanArea()) + gap;
  return std::sqrt(objects * side * side / (kPileFill * std::numbers::pi));
}

std::vector<PileSpec> drawPiles(int n, Xoshiro256& rng) {
  const int lo = (n + kMaxObjectsPerPile - 1) / kMaxObjectsPerPile;
  const int hi = std::max(lo, std::min(kMaxPiles, n / kMinObjectsPerPile));
  // One pile in half the rooms, two in a third, three in a sixth: a pile needs many objects to
  // have an inside, so the rooms with few large piles are the ones with long blocking chains.
  const int drawn = std::array{1, 1, 1, 2, 2, 3}[rng.below(6)];
  std::vector<PileSpec> piles(std::clamp(drawn, lo, hi));
  const int count = static_cast<int>(piles.size());
  const int base = std::min(kMinObjectsPerPile, n / count);
  for (PileSpec& p : piles) p.objects = base;
  for (int extra = n - base * count; extra > 0; --extra) ++piles[rng.below(piles.size())].objects;
  for (PileSpec& p : piles) {
    p.gap = quantize(rng.uniform(kMinGap, kMaxGap), 1e3);
    p.candidates = uniformInt(rng, kMinCandidates, kMaxCandidates);
  }
  return piles;
}

bool placeCentres(const Instance& room, std::vector<PileSpec>& piles, Xoshiro256& rng) {
  const double passage = 2 * room.robot.radius + 0.1;
  for (std::size_t p = 0; p < piles.size(); ++p) {
    const double radius = pileRadius(piles[p].objects, piles[p].gap);
    bool done = false;
    for (int t = 0; t < kTriesPerObject && !done; ++t) {
      const double x = rng.uniform(kCentreWallMargin, room.width - kCentreWallMargin);
      const double y = rng.uniform(kCentreWallMargin, room.height - kCentreWallMargin);
      const Vec2 c(x, y);
      const double fromHome = (c - room.home(0)).norm();
      const double nearest = radius + kExitLane;
      // Uniform over the floor, a point at distance r from the home would be drawn with density
      // growing like r; keeping it with probability nearest / r evens that out, so a pile is as
      // likely near the exit as far from it (sqrt and division are exact IEEE operations).
      done = fromHome >= nearest && rng.uniform01() * fromHome < nearest;
      for (std::size_t q = 0; q < p && done; ++q)
        done = (c - piles[q].centre).norm() >= radius + pileRadius(piles[q].objects, piles[q].gap) + passage;
      if (done) piles[p].centre = c;
    }
    if (!done) return false;
  }
  return true;
}

bool growPile(const Instance& room, const PileSpec& pile, std::vector<Object>& placed, Xoshiro256& rng) {
  for (int k = 0; k < pile.objects; ++k) {
    std::optional<Object> best;
    double radius = kPileSpread * pileRadius(k + 1, pile.gap);
    for (int widening = 0; widening < kMaxWidenings && !best; ++widening, radius *= kWidening) {
      int found = 0;
      for (int t = 0; t < kTriesPerObject && found < pile.candidates; ++t) {
        const Vec2 at = pile.centre + radius * uniformInUnitDisc(rng);
        const Object c = sampleObject(rng, kRoomShapes, static_cast<int>(placed.size()), at.x(), at.y());
        if (!fitsLayout(room, placed, c, kMinGap, pile.gap)) continue;
        ++found;
        if (!best || (c.center - pile.centre).squaredNorm() < (best->center - pile.centre).squaredNorm()) best = c;
      }
    }
    if (!best) return false;
    placed.push_back(*best);
  }
  return true;
}

// The room's four corners, the two farthest from the home last.
std::array<Vec2, 4> cornersByDistance(const Instance& room) {
  std::array<Vec2, 4> c{Vec2(0, 0), Vec2(room.width, 0), Vec2(0, room.height), Vec2(room.width, room.height)};
  const Vec2 home = room.home(0);
  std::stable_sort(c.begin(), c.end(),
                   [&](const Vec2& a, const Vec2& b) { return (a - home).norm() < (b - home).norm(); });
  return c;
}

// Rule 0: a near and a far pile (a random one of the two takes the near half of the depths) and
// one loose object by a far corner.
std::optional<std::vector<Object>> sampleSmallRoom(const Instance& room, int n, Xoshiro256& rng) {
  const int inPiles = n - 1;
  std::vector<PileSpec> piles(inPiles >= 2 * kMinInSmallPile ? 2 : 1);
  const int count = static_cast<int>(piles.size());
  int extra = inPiles - kMinInSmallPile * count;
  for (PileSpec& p : piles) p.objects = kMinInSmallPile;
  if (count == 1) {
    piles[0].objects = inPiles;
    extra = 0;
  }
  const int take = static_cast<int>(rng.below(static_cast<std::uint64_t>(extra) + 1));
  piles[0].objects += take;
  piles[count - 1].objects += extra - take;
  for (PileSpec& p : piles) {
    p.gap = quantize(rng.uniform(kMinGap, kMaxGap), 1e3);
    p.candidates = uniformInt(rng, kMinCandidates, kMaxCandidates);
  }
  const int nearPile = static_cast<int>(rng.below(static_cast<std::uint64_t>(count)));

  const double passage = 2 * room.robot.radius + 0.1;
  const Vec2 home = room.home(0);
  double farthest = 0;
  for (const Vec2& c : cornersByDistance(room)) {
    const Vec2 inset(std::clamp(c.x(), kCentreWallMargin, room.width - kCentreWallMargin),
                     std::clamp(c.y(), kCentreWallMargin, room.height - kCentreWallMargin));
    farthest = std::max(farthest, (inset - home).norm());
  }
  for (int p = 0; p < count; ++p) {
    const double radius = pileRadius(piles[p].objects, piles[p].gap);
    const double nearest = radius + kExitLane;
    const double middle = 0.5 * (nearest + farthest);
    const bool near = p == nearPile;
    bool done = false;
    for (int t = 0; t < kTriesPerObject && !done; ++t) {
      const double x = rng.uniform(kCentreWallMargin, room.width - kCentreWallMargin);
      const double y = rng.uniform(kCentreWallMargin, room.height - kCentreWallMargin);
      const Vec2 c(x, y);
      const double fromHome = (c - home).norm();
      done = near ? fromHome >= nearest && fromHome <= middle : fromHome > middle;
      for (int q = 0; q < p && done; ++q)
        done = (c - piles[q].centre).norm() >= radius + pileRadius(piles[q].objects, piles[q].gap) + passage;
      if (done) piles[p].centre = c;
    }
    if (!done) return std::nullopt;
  }
  std::vector<Object> placed;
  for (const PileSpec& pile : piles)
    if (!growPile(room, pile, placed, rng)) return std::nullopt;

  const double clearance = 2 * room.robot.radius + 0.1;
  const Vec2 corner = cornersByDistance(room)[2 + rng.below(2)];
  for (int t = 0; t < kTriesPerObject; ++t) {
    const Vec2 at = corner + kCornerReach * uniformInUnitDisc(rng);
    if (at.x() < 0 || at.x() > room.width || at.y() < 0 || at.y() > room.height) continue;
    const Object c = sampleObject(rng, kRoomShapes, static_cast<int>(placed.size()), at.x(), at.y());
    if (fitsLayout(room, placed, c, clearance, clearance)) {
      placed.push_back(c);
      return placed;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::vector<Object>> sampleClutteredLayout(const Instance& room, int n, Xoshiro256& rng) {
  if (n < kSmallRoom) return sampleSmallRoom(room, n, rng);
  std::vector<PileSpec> piles = drawPiles(n, rng);
  if (!placeCentres(room, piles, rng)) return std::nullopt;

  std::vector<Object> placed;
  for (const PileSpec& pile : piles)
    if (!growPile(room, pile, placed, rng)) return std::nullopt;
  return placed;
}

}  // namespace mrcr
