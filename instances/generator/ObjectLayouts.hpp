// Random object layouts of the generator's three kinds of room (paper Sec. V, Fig. 7). A layout
// is only geometry: feasibility is checked by the generator with the motion oracle.
//
//  - scattered: objects dispersed uniformly, each at least a robot's diameter (+ 0.1 m) from
//    every other object and wall, so nothing is blocked at the start ("isolated from each other",
//    paper Sec. II-A). Shapes: kRoomShapes (LayoutSampling.hpp).
//  - cluttered: one to three piles per room, each with its own object count, gap between
//    neighbours and place (near the exit or far, against a wall, in a corner or in the middle);
//    inner objects cannot be reached until outer ones go; below 10 objects a near pile, a far
//    pile and one loose object by a far corner. Shapes: kRoomShapes, bars included.
//    The drawing rules are documented in ClutteredLayout.cpp.
//  - pile: the cluttered layout of earlier releases, kept byte for byte so earlier results can
//    be reproduced: piles of about 15 objects (one per 15, rounded up) grown tight (gap 0.03 m)
//    in a band at 80-95% of the room's height, boxes of kPileShapes.
#pragma once
#include <optional>
#include <vector>

#include "engine/model/Instance.hpp"
#include "instances/generator/Xoshiro256.hpp"

namespace mrcr {

// n objects with ids 0..n-1 in `room` (whose objects are ignored and whose static obstacles
// they keep clear of, see fitsLayout), or nullopt when the sampler
// ran out of tries (the caller resamples). Every kind keeps every object away from the home so a
// robot can always leave it.
std::optional<std::vector<Object>> sampleScatteredLayout(const Instance& room, int n, Xoshiro256& rng);
std::optional<std::vector<Object>> sampleClutteredLayout(const Instance& room, int n, Xoshiro256& rng);
std::optional<std::vector<Object>> samplePileLayout(const Instance& room, int n, Xoshiro256& rng);

}  // namespace mrcr
