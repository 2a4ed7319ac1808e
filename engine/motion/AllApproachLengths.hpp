// AllApproachLengths: d(o, S) from every exit's home for every object o of one present set S at
// once (MODEL.md "Reachable", "Home"; paper Sec. V), as `mrcr inspect` reports them for the start.
// Asking MotionOracle::compute for each object is one A* per object and exit whose region grows
// with the room: at n = 1000 with 4 exits, 4000 searches across the room. Here each exit's home
// grows one shortest-path tree shared by all objects (ApproachTree.hpp, where the exactness
// argument is), and the objects are then read off the trees in parallel (TBB), each answer written
// to its own slot, so the result does not depend on the schedule.
// It builds its own visibility graph and grasp targets, with the oracle's constructor arguments,
// so its lengths are the oracle's; it needs no oracle (and asks none for care masks or paths).
#pragma once
#include <vector>

#include "engine/motion/MotionOracle.hpp"

namespace mrcr {

// lengths[e][o] == MotionOracle(instance, options).compute(o, present, e).length for every object
// o of `present`: infinity where o is unreachable from the home of exit e; NaN for objects not in
// `present` (their approach would stand in another graph).
std::vector<std::vector<double>> allApproachLengths(const Instance& instance, const ObjectSet& present,
                                                    const OracleOptions& options = {});

}  // namespace mrcr
