// The rules every instance obeys beyond its field types (MODEL.md "Instance"): the robot fits in
// the workspace; each exit is a gap at least one robot wide lying within its wall, and no two
// exits' gaps overlap or meet at a corner; every object and static obstacle lies inside
// [0,W] x [0,H]; object ids are unique; no two of them overlap (touching is allowed, see
// ObjectGeometry.hpp); no static obstacle comes closer than r to an exit's home.
#pragma once
#include <string>

#include "engine/model/Instance.hpp"

namespace mrcr {

// Throws InputError "<source>: <field or object>: <problem>" for the first rule broken.
void checkInstanceRules(const Instance& instance, const std::string& source);

// How messages name object index i: "objects[3] (id 7)".
std::string describeObject(const Instance& instance, int i);

}  // namespace mrcr
