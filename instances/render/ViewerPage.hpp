// ViewerPage: the self-contained HTML page of `mrcr view`: the template of instances/viewer
// (viewer.html, viewer.css and the scripts, embedded at build time by cmake/EmbedText.cmake) with
// the instance and plans inlined as JSON. Nothing is fetched when the page is opened.
#pragma once
#include <string>
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"

namespace mrcr {

struct LabelledPlan {
  const Plan* plan;
  std::string label;  // panel heading, e.g. "greedy (plan.json)"
};

// Every plan must be of `instance` (requirePlanOfInstance). Panels appear in the given order.
std::string renderViewerPage(const Instance& instance, const std::vector<LabelledPlan>& plans);

}  // namespace mrcr
