// Time-indexed store of booked inside trajectories (see BookedTrajectories.hpp).
#include "engine/timing/BookedTrajectories.hpp"

#include <algorithm>
#include <cmath>

namespace mrcr {

std::vector<TimedSegment> BookedTrajectories::insideSegments(const Trip& trip) {
  std::vector<TimedSegment> out;
  auto add = [&out](const Waypoint& a, const Waypoint& b) { out.push_back({a.p, b.p, a.t, b.t}); };
  for (std::size_t i = 1; i < trip.path.size(); ++i) add(trip.path[i - 1], trip.path[i]);
  if (!trip.path.empty() && !trip.ret.empty()) add(trip.path.back(), trip.ret.front());  // the pick
  for (std::size_t i = 1; i < trip.ret.size(); ++i) add(trip.ret[i - 1], trip.ret[i]);
  if (out.empty() && !trip.path.empty()) add(trip.path.front(), trip.path.front());
  return out;
}

void BookedTrajectories::book(const Trip& trip) {
  for (const TimedSegment& s : insideSegments(trip)) {
    const int index = static_cast<int>(segments_.size());
    segments_.push_back(s);
    seen_.push_back(0);
    const std::size_t b1 = bucketOf(std::max(s.t1, 0.0));
    if (buckets_.size() <= b1) buckets_.resize(b1 + 1);
    for (std::size_t b = bucketOf(std::max(s.t0, 0.0)); b <= b1; ++b) buckets_[b].push_back(index);
    empty_after_ = std::max(empty_after_, s.t1);
  }
}

double BookedTrajectories::closestApproach(const std::vector<TimedSegment>& segments) const {
  double best = INFINITY;
  for (const TimedSegment& p : segments)
    forEachOverlapping(p.t0, p.t1, [&](const TimedSegment& q) { best = std::min(best, mrcr::closestApproach(p, q)); });
  return best;
}

}  // namespace mrcr
