// Reading and writing mrcr-plan/1 files (MODEL.md "Plan file").
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "engine/plan/Plan.hpp"

namespace mrcr {

nlohmann::json planToJson(const Plan& plan);
// Structural parse only (types, required fields); the rules of the model are the validator's.
Plan planFromJson(const nlohmann::json& j, const std::string& source);
Plan loadPlan(const std::string& path);
// Writes atomically (temporary file + rename): a failed write leaves nothing behind.
void savePlan(const Plan& plan, const std::string& path);

}  // namespace mrcr
