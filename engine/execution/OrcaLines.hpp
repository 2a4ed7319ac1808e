// ORCA half-planes (van den Berg, Guy, Lin, Manocha, ISRR 2009, Sec. 4 and 6; RVO2's
// Agent::computeNewVelocity): one per neighbouring robot (reciprocal: each takes its share of
// the avoidance) and one per obstacle edge (the robot takes it all). Obstacle edges come from
// convex polygons given counter-clockwise, so free space is to the right of each edge.
#pragma once
#include <vector>

#include "engine/execution/LinearProgram.hpp"

namespace mrcr {

// The robot choosing a velocity, as ORCA sees it.
struct OrcaAgent {
  Vec2 position{0, 0};
  Vec2 velocity{0, 0};  // the velocity it moved with in the last step
  double radius = 0;
};

// A neighbour; `responsibility` is the share of the avoidance this robot takes: 1/2 between two
// reactive robots (ORCA's reciprocity), 1 against a robot that will not move (a picking robot).
struct OrcaNeighbour {
  Vec2 position{0, 0};
  Vec2 velocity{0, 0};
  double radius = 0;
  double responsibility = 0.5;
};

// An edge of a convex obstacle polygon: from `point` to `next_point`; `prev_direction` and
// `next_direction` are the unit directions of the neighbouring edges (RVO2's prevObstacle_ and
// nextObstacle_->unitDir_). Every vertex of a rectangle is convex.
struct ObstacleEdge {
  Vec2 point, next_point;
  Vec2 direction;       // unit, point -> next_point
  Vec2 prev_direction;  // unit direction of the edge ending at `point`
  Vec2 next_direction;  // unit direction of the edge starting at `next_point`
  double radius = 0;    // the robot's radius against this obstacle
};

// Appends the ORCA lines of obstacle edges (sorted nearest first, as RVO2 does, so that edges
// already covered by nearer ones add nothing).
void addObstacleLines(const OrcaAgent& agent, const std::vector<ObstacleEdge>& edges, double time_horizon,
                      std::vector<OrcaLine>& lines);

// Appends the ORCA line of one neighbour; `time_step` is the step used when two already overlap.
void addRobotLine(const OrcaAgent& agent, const OrcaNeighbour& other, double time_horizon, double time_step,
                  std::vector<OrcaLine>& lines);

}  // namespace mrcr
