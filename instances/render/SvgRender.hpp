// SvgRender: the picture of `mrcr render`: the workspace, its walls with the
// exit gap, the home, the objects coloured by reachability at the start and labelled with their
// ids; with a plan, each robot's paths in its own colour and the objects numbered in removal
// order (by lift time).
#pragma once
#include <string>
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"

namespace mrcr {

// `reachable[i]` is object i's reachability with every object present (startReachability);
// empty when it was not computed (objects are then drawn in a neutral colour). Static obstacles
// are drawn grey.
// `plan` may be null. Every trip's object must be an id of `instance` (checked by the caller).
// The SVG is written by hand: it is plain text, and the few elements needed (lines, polygons,
// circles, text) do not justify a drawing library.
std::string renderSvg(const Instance& instance, const std::vector<bool>& reachable, const Plan* plan);

}  // namespace mrcr
