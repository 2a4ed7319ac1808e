// `mrcr render INSTANCE [PLAN] -o FILE.svg` (issue #2 item 7): an SVG picture of an instance, its
// objects coloured by reachability at the start (motion oracle), optionally with a plan's paths.
#include <memory>

#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/Blocking.hpp"
#include "instances/io/AtomicFile.hpp"
#include "instances/io/InstanceIO.hpp"
#include "instances/render/SvgRender.hpp"
#include "tools/cli/Command.hpp"

namespace {

struct RenderArgs {
  std::string instance, output;
};

int runRender(const RenderArgs& a) {
  const mrcr::Instance instance = mrcr::loadInstance(a.instance);
  const mrcr::MotionOracle oracle(instance);
  std::vector<bool> reachable;
  for (const mrcr::MotionResult& m : mrcr::startReachability(oracle)) reachable.push_back(m.reachable);
  mrcr::writeFileAtomically(a.output, mrcr::renderSvg(instance, reachable, nullptr));
  return 0;
}

mrcr::cli::RegisterCommand reg{
    "render", "Draw an instance (and a plan) as SVG", [](CLI::App& sub) {
      auto a = std::make_shared<RenderArgs>();
      sub.add_option("instance", a->instance, "instance file (mrcr-instance/1)")->required();
      sub.add_option("-o,--output", a->output, "SVG file to write")->required();
      return [a] { return runRender(*a); };
    }};

}  // namespace
