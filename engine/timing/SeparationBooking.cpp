// Separated trip timing by path-velocity decomposition (see SeparationBooking.hpp).
#include "engine/timing/SeparationBooking.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace mrcr {
namespace {

// A start chosen after a conflict interval lies this many seconds past its end, so that the
// instant of closest approach is never shared (conflict intervals are closed).
constexpr double kGap = 1e-6;
// Window (s) of one sweep of conflict intervals: a leg's start is searched window by window, so
// that only the booked segments near the candidate starts are looked at.
constexpr double kWindowS = 4.0;
// Depth-first restarts allowed per trip before it waits for an empty room instead; real rooms
// need a handful, the budget only bounds pathological crowds.
constexpr int kNodeBudget = 512;

// Whether the axis-aligned boxes of two segments are at least `d` apart (then they never conflict).
bool farApart(const TimedSegment& p, const TimedSegment& q, double d) {
  const Vec2 plo = p.a.cwiseMin(p.b), phi = p.a.cwiseMax(p.b);
  const Vec2 qlo = q.a.cwiseMin(q.b), qhi = q.a.cwiseMax(q.b);
  const Vec2 gap = (qlo - phi).cwiseMax(plo - qhi).cwiseMax(Vec2(0, 0));
  return gap.squaredNorm() >= d * d;
}

}  // namespace

SeparationBooking::SeparationBooking(const RobotSpec& robot) : robot_(robot), clearance_(2 * robot.radius + kMargin) {}

SeparationBooking::Leg SeparationBooking::makeLeg(const std::vector<Vec2>& points, std::size_t from,
                                                  std::size_t to) const {
  Leg leg;
  double t = 0;
  for (std::size_t i = from + 1; i <= to; ++i) {
    const double t2 = advance(t, (points[i] - points[i - 1]).norm(), robot_.max_speed);
    leg.segments.push_back({points[i - 1], points[i], t, t2});
    t = t2;
  }
  if (leg.segments.empty()) leg.segments.push_back({points[from], points[from], 0, 0});
  leg.duration = t;
  leg.end = points[to];
  return leg;
}

SeparationBooking::Leg SeparationBooking::makeReturn(const std::vector<Vec2>& points,
                                                     const std::vector<Vec2>* back) const {
  if (back) {
    // The written return merges repeated points (walkForward); so does its leg.
    std::vector<Vec2> distinct;
    for (const Vec2& p : *back)
      if (distinct.empty() || distinct.back() != p) distinct.push_back(p);
    return makeLeg(distinct, 0, distinct.size() - 1);
  }
  std::vector<Vec2> reversed(points.rbegin(), points.rend());
  return makeLeg(reversed, 0, reversed.size() - 1);
}

double SeparationBooking::earliestStart(const Leg& leg, double x) const {
  const double window = std::max(leg.duration, kWindowS);
  std::vector<TimeInterval> conflicts;
  for (;;) {
    const double hi = x + window;
    conflicts.clear();
    booked_.forEachOverlapping(x, hi + leg.duration, [&](const TimedSegment& q) {
      for (const TimedSegment& p : leg.segments) {
        if (q.t1 < x + p.t0 || q.t0 > hi + p.t1 || farApart(p, q, clearance_)) continue;
        if (const auto c = conflictingStarts(p, q, clearance_); c && c->hi >= x && c->lo <= hi) conflicts.push_back(*c);
      }
    });
    std::sort(conflicts.begin(), conflicts.end(), [](auto& a, auto& b) { return a.lo < b.lo; });
    double start = x;
    for (const TimeInterval& c : conflicts) {
      if (c.lo > start) break;
      start = std::max(start, c.hi + kGap);
    }
    if (start <= hi) return start;
    x = start;  // every start in this window conflicts: go on from the last conflict's end
  }
}

std::optional<TimeInterval> SeparationBooking::standingBlock(const Vec2& p, double from, double until) const {
  std::vector<TimeInterval> blocks;
  auto collect = [&](double lo, double hi) {
    booked_.forEachOverlapping(lo, hi, [&](const TimedSegment& q) {
      if (farApart({p, p, 0, 0}, q, clearance_)) return;
      if (const auto b = closerThan(p, q, clearance_); b && b->hi >= lo && b->lo <= hi) blocks.push_back(*b);
    });
  };
  collect(from, until);
  if (blocks.empty()) return std::nullopt;
  std::sort(blocks.begin(), blocks.end(), [](auto& a, auto& b) { return a.lo < b.lo; });
  TimeInterval block = blocks.front();
  // Extend the passage while blocks overlap it, looking further ahead as it grows.
  double looked = until;
  for (;;) {
    for (const TimeInterval& b : blocks)
      if (b.lo <= block.hi + kGap) block.hi = std::max(block.hi, b.hi);
    if (block.hi <= looked) return block;
    blocks.clear();
    collect(looked, block.hi + kWindowS);
    looked = block.hi + kWindowS;
    std::sort(blocks.begin(), blocks.end(), [](auto& a, auto& b) { return a.lo < b.lo; });
  }
}

// One trip's depth-first search over the starts of its legs: leg j leaves stop j - 1 (leg 0
// leaves home, from outside; the last leg is the return from the grasp point).
struct SeparationBooking::Search {
  const SeparationBooking& booking;
  std::vector<Leg> legs;
  std::vector<Stop> stops;       // one per leg but the last; the last stop is the grasp point
  std::vector<double> start;     // per leg, the chosen start
  std::vector<double> earliest;  // per leg, the earliest start it was offered
  int nodes = 0;

  enum class Kind { Done, Blocked, OverBudget };
  struct Result {
    Kind kind;
    double block_end = 0;  // Blocked: the end of the passage that the robot could not wait out
  };

  Result run(std::size_t j, double arrived, double from) {
    earliest[j] = from;
    double x = from;
    for (;;) {
      if (++nodes > kNodeBudget) return {Kind::OverBudget};
      const double c = booking.earliestStart(legs[j], x);
      if (j > 0)
        if (const auto block = booking.standingBlock(legs[j - 1].end, arrived, c)) return {Kind::Blocked, block->hi};
      start[j] = c;
      if (j + 1 == legs.size()) return {Kind::Done};
      const double arrive = c + legs[j].duration;
      double leave = std::max(arrive, stops[j].earliest);
      if (j + 2 == legs.size()) leave += booking.robot_.pick_time;  // stop j is the grasp point
      const Result r = run(j + 1, arrive, leave);
      if (r.kind != Kind::Blocked) return r;
      // Arriving at stop j any earlier meets the same passage: arrive after it.
      x = std::max(std::nextafter(c, INFINITY), r.block_end + kGap - legs[j].duration);
    }
  }
};

std::vector<TimedSegment> SeparationBooking::timedSegments(const OutboundGeometry& g, const SeparatedTiming& timing,
                                                           const std::vector<Vec2>* back) const {
  Trip trip;
  walkOut(g, timing.depart, robot_.max_speed, timing.waits, [&](const Vec2& p, double t) {
    trip.path.push_back({p, t});
  });
  const auto emit = [&](const Vec2& p, double t) { trip.ret.push_back({p, t}); };
  if (back)
    walkForward(*back, timing.lift, robot_.max_speed, emit);
  else
    walkBack(g.points, timing.lift, robot_.max_speed, emit);
  return BookedTrajectories::insideSegments(trip);
}

SeparatedTiming SeparationBooking::retime(const std::vector<Vec2>& path, const std::vector<PathWait>& waits,
                                          double depart, const std::vector<Vec2>* back) {
  const auto t0 = std::chrono::steady_clock::now();
  const OutboundGeometry g = outboundGeometry(path, waits);
  const int grasp = static_cast<int>(g.points.size()) - 1;

  // Stops: the distinct wait points in path order, then the grasp point.
  Search search{*this, {}, {}, {}, {}, 0};
  for (std::size_t w = 0; w < waits.size(); ++w) {
    const int at = g.waitAt[w];
    if (at < 0) continue;
    if (search.stops.empty() || search.stops.back().point != at) search.stops.push_back({at, -INFINITY});
    search.stops.back().earliest = std::max(search.stops.back().earliest, waits[w].until);
  }
  if (search.stops.empty() || search.stops.back().point != grasp) search.stops.push_back({grasp, -INFINITY});
  int from = 0;
  for (const Stop& s : search.stops) {
    search.legs.push_back(makeLeg(g.points, from, s.point));
    from = s.point;
  }
  search.legs.push_back(makeReturn(g.points, back));
  search.start.assign(search.legs.size(), 0);
  search.earliest.assign(search.legs.size(), 0);

  auto timingOf = [&](const Search& s) {
    SeparatedTiming timing{s.start[0], waits, s.start.back()};
    for (std::size_t w = 0; w < waits.size(); ++w) {
      if (g.waitAt[w] < 0) continue;
      const auto stop =
          std::find_if(s.stops.begin(), s.stops.end(), [&](const Stop& st) { return st.point == g.waitAt[w]; });
      timing.waits[w].until = s.start[stop - s.stops.begin() + 1];
    }
    // The legs' relative times round differently from the walk of the written waypoints by an
    // ulp or so: the lift is taken from the walk, so that lift >= arrival + pick_time holds.
    const double arrive = walkOut(g, timing.depart, robot_.max_speed, timing.waits, [](const Vec2&, double) {});
    timing.lift = std::max(timing.lift, arrive + robot_.pick_time);
    return timing;
  };
  // The written trajectory is what is checked, against half the margin.
  auto clearOf = [&](const SeparatedTiming& timing, double& seen) {
    seen = booked_.closestApproach(timedSegments(g, timing, back));
    return seen >= 2 * robot_.radius + kMargin / 2;
  };

  SeparatedTiming timing;
  double seen = INFINITY;
  bool found = search.run(0, depart, depart).kind == Search::Kind::Done;
  if (found) {
    timing = timingOf(search);
    found = clearOf(timing, seen);
  }
  if (!found) {
    // Wait outside until every booked robot is out; then nothing is in the way, and every lift
    // waited for has happened (its robot left the room after it).
    ++stats_.fallbacks;
    search.nodes = 0;
    const double empty = std::max(depart, booked_.roomEmptyAfter() + kGap);
    search.run(0, empty, empty);
    timing = timingOf(search);
    clearOf(timing, seen);
  }
  stats_.min_separation = std::min(stats_.min_separation, seen);
  if (search.start[0] > depart + kGap) ++stats_.waits;
  for (std::size_t j = 1; j < search.legs.size(); ++j)
    if (search.start[j] > search.earliest[j] + kGap) ++stats_.waits;
  stats_.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return timing;
}

void SeparationBooking::book(const Trip& trip) {
  const auto t0 = std::chrono::steady_clock::now();
  booked_.book(trip);
  ++stats_.trips;
  stats_.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace mrcr
