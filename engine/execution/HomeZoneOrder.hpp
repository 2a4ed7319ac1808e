// HomeZoneOrder: the ordered use of each exit's home area during execution (MODEL.md "Inside and
// outside", "Robot-robot separation"; paper Sec. V executes plans with ORCA). Robots waiting to
// enter, robots coming home to drop and robots setting off after a departure all need the few
// square metres around an exit's home; ORCA alone lets them push into it together, and they
// stall there. A team at a door takes turns: per exit, a first-come order for the home zone, a
// disc of ExecutionOptions::home_zone_radius around the home.
//   - A robot outside that is ready to depart (and whose path is open, MODEL.md "Lookahead")
//     asks; it enters the room only at the head of the order (it waits outside, as before).
//   - A robot returning to that home asks once within home_zone_radius + home_zone_hold of it;
//     until it is at the head it holds there, on its return path outside the zone, and ORCA
//     treats it as a standing robot that still makes way. A robot whose return starts inside
//     the zone (it picked there) is already in it and neither asks nor holds.
//   - The head releases the zone when it has left it: a departed robot once it is farther than
//     home_zone_radius from the home, picks (it then stands still), or leaves the room again; a
//     returning robot once it is home (it leaves the room to drop).
// First-come: by the time of asking, then the earlier planned event, then the lower id. The
// order is a turn-taking rule on top of ORCA and the exact checks, which still keep every motion
// safe; during the completion fallback (SimulationFallback.cpp) it is suspended.
#pragma once
#include <vector>

#include "engine/execution/ExecutionOptions.hpp"
#include "engine/execution/RobotAgent.hpp"
#include "engine/model/Instance.hpp"

namespace mrcr {

class HomeZoneOrder {
 public:
  HomeZoneOrder(const Instance& instance, const ExecutionOptions& options);

  bool enabled() const { return enabled_; }
  // Robot `a` asks at `t` for the zone of `exit`: to depart from it (it is outside there) or to
  // come home to it (it is returning there). Asking again changes nothing.
  void ask(int exit, const RobotAgent& a, double t);
  // Releases heads that have left their zone, forgets robots that no longer ask, and gives each
  // free zone to the first in its order. Call once per step, before asking whether one may go.
  void update(const std::vector<RobotAgent>& robots);
  bool isHead(int exit, int robot) const { return zones_[exit].head == robot; }
  // A returning robot within this distance (m) of the home asks, and holds until at the head.
  double holdDistance() const { return radius_ + hold_; }
  double radius() const { return radius_; }

 private:
  enum class Kind { Depart, Return };
  struct Request {
    double time, planned_event;
    int robot;
    Kind kind;
    std::size_t trip;  // the robot's current trip when it asked: a later trip asks anew
  };
  struct Zone {
    Vec2 home;
    std::vector<Request> line;  // waiting, in order
    int head = -1;
    Request head_request{};
    bool entered = false;  // a departing head has been inside
  };
  bool stillAsks(const Zone& z, const Request& q, const RobotAgent& a) const;
  bool released(Zone& z, const RobotAgent& a) const;

  bool enabled_;
  double radius_, hold_;
  std::vector<Zone> zones_;
};

}  // namespace mrcr
