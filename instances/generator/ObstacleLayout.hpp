// ObstacleLayout: the static obstacles of `mrcr generate --obstacles M` (MODEL.md "Static
// obstacles"; the single-robot predecessor of the paper, Tang and Yu, ISRR 2019, clears rooms
// with such fixed furniture). M rectangles that never move, drawn before the objects (which then
// keep clear of them, LayoutSampling.hpp fitsLayout), in this order of draws per obstacle:
//  1. Kind: a wall segment with probability 1/2, else a pillar.
//  2. A pillar is a square of side uniform in [0.3, 0.6] m, yaw uniform in [0, pi/2), centred
//     uniformly on the floor.
//     A wall segment is a slab 0.15 m thick that juts perpendicularly out of a wall drawn
//     uniformly among the four, touching it, for a length uniform in [0.25, 0.5] of the room's
//     side, at a position along the wall drawn uniformly. Its free end leaves at least half the
//     room to the opposite wall, and two segments leave corridors between them.
//  3. A draw is kept when every corner lies in the room and the obstacle keeps a passage of
//     2 r + 0.1 m (a robot's diameter and 10 cm) from every other obstacle and from every wall
//     but the one a segment stands on, and at least kHomeKeepOut + 2 r + 0.1 m from every exit's
//     home; up to kTriesPerObject draws per obstacle, then the room is redrawn.
// Why the room stays connected: inflated by r, each obstacle meets the boundary of the free box
// in at most one connected piece (a segment at its foot, a pillar not at all) and no two inflated
// obstacles meet, so no chain of obstacles closes off a pocket of floor. Objects keep the same
// passage from obstacles; feasibility itself is still decided by the motion oracle
// (InstanceGenerator.cpp), and a room that fails is redrawn, obstacles and objects, from the
// continuing random stream (deterministic per seed).
// Positions and sizes are whole millimetres, yaws 1e-4 rad (LayoutSampling.hpp quantize).
#pragma once
#include <optional>
#include <vector>

#include "engine/model/Instance.hpp"
#include "instances/generator/Xoshiro256.hpp"

namespace mrcr {

// `count` obstacles for `room` (its objects and obstacles are ignored), ids 0..count-1 (their
// index, as the loader numbers them), or nullopt when some obstacle found no place.
std::optional<std::vector<Object>> sampleObstacleLayout(const Instance& room, int count, Xoshiro256& rng);

}  // namespace mrcr
