// ViewerData: the instance and plans as the JSON the viewer page reads (instances/viewer/app.js).
// It is the model of MODEL.md ("Instance", "Plan file") made ready to draw: objects and obstacles
// as corner lists, exits with their centre and home, trips naming objects by index.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"

namespace mrcr {

nlohmann::json viewerInstanceJson(const Instance& instance);
// Every trip's object must be an id of `instance` (requirePlanOfInstance). `label` heads the
// plan's panel (its planner, and which file it came from).
nlohmann::json viewerPlanJson(const Instance& instance, const Plan& plan, const std::string& label);

}  // namespace mrcr
