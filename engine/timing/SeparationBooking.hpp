// SeparationBooking: separated timing of trips by path-velocity decomposition (Kant and Zucker,
// "Toward efficient trajectory planning: the path-velocity decomposition", IJRR 1986), for
// MODEL.md "Robot-robot separation". Trips are booked one after the other; a new trip keeps its
// geometric path (out path, pick at the grasp point, return: retraced, or with several exits the
// given path to the home of the trip's exit) and only its timing is
// chosen, against the trips booked before it, which never move again:
//  - it may wait outside before departing, at each of its lookahead wait points, and at the
//    grasp point before lifting (MODEL.md "A trip": lift >= arrival + pick_time);
//  - between those stops it drives at top speed;
//  - at every instant at which it and a booked robot are both inside, their centres are at
//    least 2 r + kMargin apart (entering therefore needs the home clear).
// The search is exact over that family: each leg between stops is rigid once its start is
// fixed, and the starts at which a rigid leg meets a booked segment form one interval
// (ClosestApproach.hpp), so the earliest feasible start of a leg is found by sweeping those
// intervals, not by stepping time. A leg whose next stop cannot be held long enough is restarted
// to arrive after the blocking passage (depth-first over the stops). A trip can always wait
// until the room is empty, so booking never fails; the few searches that exceed a node budget do
// exactly that, and are counted.
#pragma once
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/timing/BookedTrajectories.hpp"
#include "engine/timing/TripWalk.hpp"

namespace mrcr {

// The timing chosen for a trip: departure, the same waits (same arcs) with their leave times,
// and the lift (the end of the wait at the grasp point).
struct SeparatedTiming {
  double depart = 0;
  std::vector<PathWait> waits;
  double lift = 0;
};

struct SeparationStats {
  int trips = 0;                     // trips booked
  int waits = 0;                     // stops held longer than the unseparated timing would (departure included)
  int fallbacks = 0;                 // searches over budget that waited for an empty room
  double wall_s = 0;                 // time spent in retime() and book()
  double min_separation = INFINITY;  // smallest centre distance to a booked robot while both inside
};

class SeparationBooking {
 public:
  // Centres are kept 2 r + kMargin apart (metres), so that rounding in a checker that recomputes
  // the distances never sees less than 2 r.
  static constexpr double kMargin = 1e-3;

  explicit SeparationBooking(const RobotSpec& robot);

  // The earliest separated timing of a trip that leaves home along `path` no earlier than
  // `depart`, with `waits` (sorted by arc) whose `until` are the earliest leave times (the lifts
  // it waits for), and pick time from the robot spec. `back`: the return's points (grasp point
  // first, MODEL.md "A trip" step 3), or nullptr for a return that retraces the outbound points.
  SeparatedTiming retime(const std::vector<Vec2>& path, const std::vector<PathWait>& waits, double depart,
                         const std::vector<Vec2>* back = nullptr);
  // Books a trip as written in the plan; later trips keep clear of it.
  void book(const Trip& trip);

  const SeparationStats& stats() const { return stats_; }
  const BookedTrajectories& booked() const { return booked_; }

 private:
  struct Leg {
    std::vector<TimedSegment> segments;  // times relative to the leg's start
    double duration = 0;
    Vec2 end{0, 0};
  };
  struct Stop {
    int point = 0;        // index in the outbound geometry
    double earliest = 0;  // no leaving before this (a lift it waits for), -inf if none
  };
  struct Search;

  Leg makeLeg(const std::vector<Vec2>& points, std::size_t from, std::size_t to) const;
  Leg makeReturn(const std::vector<Vec2>& points, const std::vector<Vec2>* back) const;
  // The earliest start >= x at which `leg` keeps clear of every booked robot.
  double earliestStart(const Leg& leg, double x) const;
  // The first interval of times meeting [from, until] at which a robot standing at p would be
  // too close to a booked one, merged with the intervals that overlap it (its end is when the
  // passage is over); nullopt if there is none.
  std::optional<TimeInterval> standingBlock(const Vec2& p, double from, double until) const;
  std::vector<TimedSegment> timedSegments(const OutboundGeometry& g, const SeparatedTiming& timing,
                                          const std::vector<Vec2>* back) const;

  RobotSpec robot_;
  double clearance_;  // 2 r + kMargin
  BookedTrajectories booked_;
  SeparationStats stats_;
};

}  // namespace mrcr
