// BookedTrajectories: the timed polylines of the trips booked so far, while their robots are
// inside (MODEL.md "Inside and outside": from a trip's first `path` waypoint to the last
// `return` waypoint, the pick at the grasp point included), indexed by time so that a question
// about a time window looks only at the segments that overlap it.
#pragma once
#include <vector>

#include "engine/plan/Plan.hpp"
#include "engine/timing/ClosestApproach.hpp"

namespace mrcr {

class BookedTrajectories {
 public:
  // The inside part of `trip` as segments: out path, the wait at the grasp point until lift,
  // the return.
  static std::vector<TimedSegment> insideSegments(const Trip& trip);

  void book(const Trip& trip);
  // Calls f(segment) once for every booked segment whose time interval meets [lo, hi].
  template <class F>
  void forEachOverlapping(double lo, double hi, F&& f) const {
    if (hi < 0 || buckets_.empty()) return;
    const std::size_t b0 = bucketOf(std::max(lo, 0.0)), b1 = std::min(bucketOf(hi), buckets_.size() - 1);
    ++query_;
    for (std::size_t b = b0; b <= b1; ++b)
      for (int i : buckets_[b]) {
        if (seen_[i] == query_) continue;
        seen_[i] = query_;
        const TimedSegment& s = segments_[i];
        if (s.t1 >= lo && s.t0 <= hi) f(s);
      }
  }
  // After this time no booked robot is inside: a trip that departs later meets nobody.
  double roomEmptyAfter() const { return empty_after_; }
  // The smallest distance between `segments` and any booked segment at a common instant
  // (+infinity if they never share one).
  double closestApproach(const std::vector<TimedSegment>& segments) const;
  std::size_t size() const { return segments_.size(); }

 private:
  // Buckets of this many seconds: about one segment of a typical trip, so that a window query
  // visits few buckets and a bucket holds few segments.
  static constexpr double kBucketS = 2.0;
  std::size_t bucketOf(double t) const { return static_cast<std::size_t>(t / kBucketS); }

  std::vector<TimedSegment> segments_;
  std::vector<std::vector<int>> buckets_;
  mutable std::vector<unsigned> seen_;  // per segment: the last query that visited it
  mutable unsigned query_ = 0;
  double empty_after_ = 0;
};

}  // namespace mrcr
