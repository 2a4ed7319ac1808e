// `mrcr render INSTANCE [PLAN] [--time T] -o FILE.svg`: an SVG picture of an instance, its objects
// coloured by reachability at the start (motion oracle), static obstacles in grey, optionally with
// a plan's paths; with --time, the plan's state at time T instead (instances/render/SnapshotSvg.hpp).
#include <cmath>
#include <memory>
#include <optional>

#include "engine/model/InputError.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "engine/plan/PlanJson.hpp"
#include "instances/generator/Blocking.hpp"
#include "instances/io/AtomicFile.hpp"
#include "instances/io/InstanceIO.hpp"
#include "instances/render/PlanOfInstance.hpp"
#include "instances/render/SnapshotSvg.hpp"
#include "instances/render/SvgRender.hpp"
#include "tools/cli/Command.hpp"

namespace {

struct RenderArgs {
  std::string instance, plan, output;
  std::optional<double> time;  // --time: draw the state at this instant (s) instead of all paths
};

int runRender(const RenderArgs& a) {
  if (a.time && (!std::isfinite(*a.time) || *a.time < 0))
    throw mrcr::InputError("--time must be a time in seconds, at least 0");
  if (a.time && a.plan.empty()) throw mrcr::InputError("--time needs a plan to draw the state of");
  const mrcr::Instance instance = mrcr::loadInstance(a.instance);
  std::unique_ptr<mrcr::Plan> plan;
  if (!a.plan.empty()) {
    plan = std::make_unique<mrcr::Plan>(mrcr::loadPlan(a.plan));
    // The renderers trust ids and indices; a plan that does not fit is bad input, not a crash.
    mrcr::requirePlanOfInstance(instance, a.instance, *plan, a.plan, /*requireSameName=*/false);
  }
  if (a.time) {
    mrcr::writeFileAtomically(a.output, mrcr::renderSnapshotSvg(instance, *plan, *a.time));
    return 0;
  }
  // The motion oracle knows one exit; elsewhere its colours would lie, so the picture leaves
  // reachability out.
  std::vector<bool> reachable;
  if (instance.exitCount() == 1) {
    const mrcr::MotionOracle oracle(instance);
    for (const mrcr::MotionResult& m : mrcr::startReachability(oracle)) reachable.push_back(m.reachable);
  }
  mrcr::writeFileAtomically(a.output, mrcr::renderSvg(instance, reachable, plan.get()));
  return 0;
}

mrcr::cli::RegisterCommand renderCommand{
    "render", "Draw an instance (and a plan, or its state at --time T) as SVG", [](CLI::App& sub) {
      auto a = std::make_shared<RenderArgs>();
      sub.add_option("instance", a->instance, "instance file (mrcr-instance/1)")->required();
      sub.add_option("plan", a->plan, "plan file (mrcr-plan/1) to draw over the instance");
      sub.add_option("--time,-t", a->time,
                     "draw the plan's state at this time in s: robots, present and carried objects");
      sub.add_option("-o,--output", a->output, "SVG file to write")->required();
      return [a] { return runRender(*a); };
    }};

}  // namespace
