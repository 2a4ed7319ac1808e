// ExecutionOptions: the parameters of `mrcr execute` (paper Sec. V: visibility-graph paths,
// collisions among robots resolved by reciprocal collision avoidance; MODEL.md "Robot-robot
// separation"). Every parameter is documented here, where it is declared.
#pragma once
#include <cstdint>
#include <string>

namespace mrcr {

struct ExecutionOptions {
  // Reactive method. Only "orca" (optimal reciprocal collision avoidance, van den Berg, Guy, Lin,
  // Manocha, ISRR 2009: the RVO2 algorithm) is implemented.
  std::string method = "orca";
  // Simulation step (s). Every robot chooses one velocity per step; the executed waypoints lie on
  // this grid (after merging collinear equal-speed steps). 0.1 s is 0.1 m at v = 1, a third of
  // the default radius, so ORCA sees every encounter several steps ahead.
  double time_step = 0.1;
  // Seed of the symmetry-breaking perturbation of preferred velocities (RVO2's examples add the
  // same kind of noise). It is applied only while another robot is within neighbour_distance,
  // so a robot alone follows its path exactly.
  std::uint64_t seed = 1;
  // Magnitude of that perturbation, as a fraction of the top speed v.
  double perturbation = 1e-3;

  // ORCA (RVO2's agent parameters). Robots farther than this (m, centre to centre) are ignored.
  double neighbour_distance = 3.0;
  // At most this many nearest robots give ORCA lines (RVO2's maxNeighbors).
  int max_neighbours = 10;
  // Time horizon (s) of robot-robot velocity obstacles: velocities that stay collision-free for
  // this long are admissible. Larger means earlier, gentler avoidance.
  double time_horizon = 2.0;
  // Time horizon (s) for object and wall segments. Short, because planned paths graze the
  // inflated objects and a long horizon would push robots off them.
  double time_horizon_obstacles = 0.5;
  // ORCA sees each robot with radius r + robot_margin (m), so the exact continuous check that
  // keeps centres >= 2 r apart rarely has to stop anyone.
  double robot_margin = 0.02;
  // ORCA sees each object with the robot radius r + obstacle_margin (m). It must stay below the
  // motion oracle's clearance margin (1e-5), or planned paths, which keep r + 1e-5, look blocked.
  double obstacle_margin = 5e-6;

  // Stall handling. A robot inside that has not shortened its remaining route by
  // stall_progress (m) for stall_seconds (s) while it is free to move is stalled.
  double stall_seconds = 4.0;
  double stall_progress = 0.05;
  // The robot that yields backs off along its own executed trajectory by this distance (m)...
  double backoff_distance = 1.2;
  // ...and then holds still this long (s) before it follows its path again. One that backs off
  // all the way to its home leaves the room and departs again after hold_seconds.
  double hold_seconds = 3.0;
  // Completion fallback (SimulationFallback.cpp), for stalls that yielding does not settle: when
  // no robot has arrived anywhere (grasp point or home) for fallback_seconds (s) since the first
  // stall after the last arrival, one robot gets priority and every other robot inside that is
  // not picking retraces its own leg (a departing one leaves the room); departures wait until the
  // priority robot arrives.
  double fallback_seconds = 12.0;
  // A robot whose grasp point or home another robot stands within 2 r of waits while within
  // 2 r + goal_standoff (m) of it, so that the other can leave.
  double goal_standoff = 0.3;
  // A robot departs only when no robot inside is within 2 r + home_margin (m) of its home.
  double home_margin = 0.05;
  // ...and while a robot returning there is within 2 r + goal_standoff + queue_margin (m) of it.
  double queue_margin = 0.5;
  // Ordered use of each exit's home area (HomeZoneOrder.hpp): per exit, a first-come order for
  // the disc of home_zone_radius (m) around the home; only the robot at its head may enter it
  // (to depart, or to come home), and it releases the disc once it has left it. The radius
  // exceeds 2 r + goal_standoff + queue_margin (1.4 m at r = 0.3), so a robot holding at its edge
  // does not keep a departure waiting.
  bool home_zone_order = true;
  double home_zone_radius = 1.5;
  // A returning robot not at the head holds once within home_zone_radius + home_zone_hold (m) of
  // the home: two steps at v = 1, so it stops before the disc.
  double home_zone_hold = 0.2;

  // Last resort (SeparatedFallback.hpp): when no robot has arrived anywhere (grasp point or
  // home) for retime_seconds (s) while a robot is inside, the stall has outlived the stall
  // resolver and the completion fallback; the reactive run is abandoned and the whole plan is
  // re-timed with the separated timing (SeparatedReplay), which the robots follow instead. It must
  // exceed the longest leg plus a pick (the paper's rooms: legs under 30 m at 1 m/s) and several
  // fallback_seconds, so that only a persistent stall triggers it.
  double retime_seconds = 90.0;
  // Bound on simulated time: an execution that has not finished by
  // max_time_factor * planned makespan + max_time_extra (s) is abandoned the same way (so a
  // livelock that keeps moving without arriving never loops forever), naming its unfinished robots.
  double max_time_factor = 10.0;
  double max_time_extra = 600.0;

  // Write the wall time into stats.execution.wall_s. Off, two runs with the same input and seed
  // write byte-identical files (the simulation itself never reads the clock).
  bool record_wall_time = true;
};

}  // namespace mrcr
