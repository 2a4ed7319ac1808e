// `mrcr render INSTANCE [PLAN] -o FILE.svg`: an SVG picture of an instance, its objects coloured
// by reachability at the start (motion oracle), static obstacles in grey, optionally with a
// plan's paths.
#include <memory>

#include "engine/model/InputError.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "engine/plan/PlanJson.hpp"
#include "instances/generator/Blocking.hpp"
#include "instances/io/AtomicFile.hpp"
#include "instances/io/InstanceIO.hpp"
#include "instances/render/SvgRender.hpp"
#include "tools/cli/Command.hpp"

namespace {

struct RenderArgs {
  std::string instance, plan, output;
};

int runRender(const RenderArgs& a) {
  const mrcr::Instance instance = mrcr::loadInstance(a.instance);
  // The motion oracle knows one exit and no static obstacles; elsewhere its colours would lie,
  // so the picture leaves reachability out.
  std::vector<bool> reachable;
  if (instance.obstacles.empty() && instance.exitCount() == 1) {
    const mrcr::MotionOracle oracle(instance);
    for (const mrcr::MotionResult& m : mrcr::startReachability(oracle)) reachable.push_back(m.reachable);
  }
  std::unique_ptr<mrcr::Plan> plan;
  if (!a.plan.empty()) {
    plan = std::make_unique<mrcr::Plan>(mrcr::loadPlan(a.plan));
    // The renderer trusts object ids; a plan of another instance is bad input, not a crash.
    for (std::size_t t = 0; t < plan->trips.size(); ++t)
      if (instance.indexOfId(plan->trips[t].object) < 0)
        throw mrcr::InputError(a.plan + ": trips[" + std::to_string(t) + "].object " +
                               std::to_string(plan->trips[t].object) + " is not an object of " +
                               a.instance);
  }
  mrcr::writeFileAtomically(a.output, mrcr::renderSvg(instance, reachable, plan.get()));
  return 0;
}

mrcr::cli::RegisterCommand reg{
    "render", "Draw an instance (and a plan) as SVG", [](CLI::App& sub) {
      auto a = std::make_shared<RenderArgs>();
      sub.add_option("instance", a->instance, "instance file (mrcr-instance/1)")->required();
      sub.add_option("plan", a->plan, "plan file (mrcr-plan/1) to draw over the instance");
      sub.add_option("-o,--output", a->output, "SVG file to write")->required();
      return [a] { return runRender(*a); };
    }};

}  // namespace
