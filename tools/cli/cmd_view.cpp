// `mrcr view INSTANCE PLAN [PLAN ...] -o view.html`: one self-contained HTML page that animates
// the plans side by side on one clock (instances/render/ViewerPage.hpp; the page's template is
// instances/viewer). Plans of another instance are refused (exit 2, nothing written).
#include <filesystem>
#include <memory>

#include "engine/plan/PlanJson.hpp"
#include "instances/io/AtomicFile.hpp"
#include "instances/io/InstanceIO.hpp"
#include "instances/render/PlanOfInstance.hpp"
#include "instances/render/ViewerPage.hpp"
#include "tools/cli/Command.hpp"

namespace {

struct ViewArgs {
  std::string instance, output;
  std::vector<std::string> plans;
};

int runView(const ViewArgs& a) {
  const mrcr::Instance instance = mrcr::loadInstance(a.instance);
  std::vector<mrcr::Plan> plans;
  plans.reserve(a.plans.size());
  for (const std::string& path : a.plans) {
    plans.push_back(mrcr::loadPlan(path));
    mrcr::requirePlanOfInstance(instance, a.instance, plans.back(), path, /*requireSameName=*/true);
  }
  std::vector<mrcr::LabelledPlan> labelled;
  for (std::size_t i = 0; i < plans.size(); ++i)
    labelled.push_back(
        {&plans[i], plans[i].planner + " (" + std::filesystem::path(a.plans[i]).filename().string() + ")"});
  mrcr::writeFileAtomically(a.output, mrcr::renderViewerPage(instance, labelled));
  return 0;
}

mrcr::cli::RegisterCommand viewCommand{
    "view", "Animate plans of one instance side by side in a self-contained HTML page", [](CLI::App& sub) {
      auto a = std::make_shared<ViewArgs>();
      sub.add_option("instance", a->instance, "instance file (mrcr-instance/1)")->required();
      sub.add_option("plans", a->plans, "plan files (mrcr-plan/1) of that instance, one panel each")->required();
      sub.add_option("-o,--output", a->output, "HTML file to write")->required();
      return [a] { return runView(*a); };
    }};

}  // namespace
