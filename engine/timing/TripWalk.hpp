// TripWalk: how a trip's geometric path becomes timed waypoints (MODEL.md "Motion", "A trip"):
// the outbound leg's distinct points with the places where it may stop, and the walks at top
// speed out (stopping where told) and back (retracing the same points). TimingModel and the
// separation booking both time trips through these functions, so the waypoints a plan file
// holds are, to the last bit, the ones either of them reasoned about.
#pragma once
#include <cmath>
#include <vector>

#include "engine/model/Instance.hpp"

namespace mrcr {

// A wait on the way out: stop at arc length `arc` along the path until `until`.
struct PathWait {
  double arc;
  double until;
};

// The time after `t` at which a robot at speed v has covered `len`: t + len/v, rounded up so
// that (t' - t) * v >= len holds in floating point (a checker never sees a speed above v).
inline double advance(double t, double len, double v) {
  double t2 = t + len / v * (1.0 + 1e-9);
  while ((t2 - t) * v < len) t2 = std::nextafter(t2, INFINITY);
  return t2;
}

// The outbound leg's distinct points (path vertices and wait points, consecutive duplicates
// merged) and, per wait of the sorted `waits`, the index of the point where it happens (-1 for a
// wait at or beyond the path's end, which never happens).
struct OutboundGeometry {
  std::vector<Vec2> points;
  std::vector<int> waitAt;
};

inline OutboundGeometry outboundGeometry(const std::vector<Vec2>& path, const std::vector<PathWait>& waits) {
  OutboundGeometry g;
  g.waitAt.assign(waits.size(), -1);
  auto push = [&g](const Vec2& p) {
    if (g.points.empty() || g.points.back() != p) g.points.push_back(p);
  };
  push(path[0]);
  double arc = 0;
  std::size_t w = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2& a = path[i - 1];
    const Vec2& b = path[i];
    const double len = (b - a).norm();
    for (; w < waits.size() && waits[w].arc < arc + len; ++w) {
      const double s = waits[w].arc - arc;
      if (s > 0) push(a + (b - a) * (s / len));
      g.waitAt[w] = static_cast<int>(g.points.size()) - 1;
    }
    push(b);
    arc += len;
  }
  return g;
}

// Walks the outbound points at top speed from `depart`, stopping for `waits` (the ones of the
// geometry, by index); calls emit(point, time) for every waypoint (a wait emits its point twice).
// Returns the arrival time at the last point.
template <class Emit>
double walkOut(const OutboundGeometry& g, double depart, double v, const std::vector<PathWait>& waits, Emit&& emit) {
  double t = depart;
  std::size_t w = 0;
  for (std::size_t j = 0; j < g.points.size(); ++j) {
    if (j > 0) t = advance(t, (g.points[j] - g.points[j - 1]).norm(), v);
    emit(g.points[j], t);
    for (; w < waits.size() && (g.waitAt[w] < 0 || g.waitAt[w] <= static_cast<int>(j)); ++w)
      if (g.waitAt[w] == static_cast<int>(j) && waits[w].until > t) {
        t = waits[w].until;
        emit(g.points[j], t);
      }
  }
  return t;
}

// The walks of a trip without waits over its path's leg lengths (MotionResult::legs), without
// building an OutboundGeometry: out from `depart`, the same arrival as walkOut over
// outboundGeometry(path, {}) to the last bit (that geometry only merges repeated vertices, and
// advance() over a zero length returns its start exactly); back from `lift`, the same as
// walkBack over the path's points.
inline double walkLegsOut(const std::vector<double>& legs, double depart, double v) {
  double t = depart;
  for (const double len : legs) t = advance(t, len, v);
  return t;
}
inline double walkLegsBack(const std::vector<double>& legs, double lift, double v) {
  double t = lift;
  for (std::size_t i = legs.size(); i-- > 0;) t = advance(t, legs[i], v);
  return t;
}

// The return leg: the outbound points in reverse order, at top speed from `lift`.
template <class Emit>
double walkBack(const std::vector<Vec2>& points, double lift, double v, Emit&& emit) {
  double t = lift;
  emit(points.back(), t);
  for (std::size_t i = points.size() - 1; i-- > 0;) {
    t = advance(t, (points[i + 1] - points[i]).norm(), v);
    emit(points[i], t);
  }
  return t;
}

// A return that need not retrace (several exits: grasp point -> the home of the trip's exit):
// `points` in travel order, at top speed from `lift`, repeated points merged.
template <class Emit>
double walkForward(const std::vector<Vec2>& points, double lift, double v, Emit&& emit) {
  double t = lift;
  emit(points.front(), t);
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (points[i] == points[i - 1]) continue;
    t = advance(t, (points[i] - points[i - 1]).norm(), v);
    emit(points[i], t);
  }
  return t;
}

}  // namespace mrcr
