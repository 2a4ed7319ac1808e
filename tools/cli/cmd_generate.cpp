// `mrcr generate`: writes a random feasible instance (InstanceGenerator.hpp; paper Sec. V) and
// prints the share of objects unreachable at the start.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

#include "engine/model/ObjectSet.hpp"
#include "instances/generator/Blocking.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tools/cli/Command.hpp"
#include "tools/cli/NumberOption.hpp"

namespace {

struct GenerateArgs {
  std::string kind = "cluttered";
  int objects = 10;
  std::uint64_t seed = 1;
  std::string exit = "narrow";
  double size = 10;
  int exits = 1;
  int obstacles = 0;
  std::string output;
};

int runGenerate(const GenerateArgs& a) {
  mrcr::GeneratorOptions options;
  options.kind = mrcr::layoutKindFromString(a.kind);
  options.objects = a.objects;
  options.seed = a.seed;
  options.exit = mrcr::exitWidthFromString(a.exit);
  options.size = a.size;
  options.exits = a.exits;
  options.obstacles = a.obstacles;
  const mrcr::GeneratedInstance g = mrcr::generateInstance(options);
  mrcr::saveInstance(g.instance, a.output);
  const double share = mrcr::unreachableShare(g.reachable_at_start);
  const int blocked = static_cast<int>(std::lround(share * g.instance.size()));
  std::printf("%s: %s, %d objects, %d unreachable at the start (%.1f%%)\n", a.output.c_str(), g.instance.name.c_str(),
              g.instance.size(), blocked, 100.0 * share);
  return 0;
}

mrcr::cli::RegisterCommand generateCommand{
    "generate", "Write a random feasible instance (scattered, cluttered or pile; the paper's Fig. 7)",
    [](CLI::App& sub) {
      auto a = std::make_shared<GenerateArgs>();
      sub.add_option("--kind", a->kind,
                     "scattered | cluttered (1-3 varied piles) | pile (the cluttered rooms of earlier "
                     "releases, byte for byte)")
          ->check(CLI::IsMember({"scattered", "cluttered", "pile"}))
          ->capture_default_str();
      sub.add_option("--objects,-n", a->objects, "number of objects")
          ->check(mrcr::cli::integerIn(1, std::numeric_limits<int>::max()))
          ->capture_default_str();
      sub.add_option("--seed,-s", a->seed, "random seed (same seed, same file on every machine)")
          ->check(mrcr::cli::seedValue())
          ->capture_default_str();
      sub.add_option("--exit", a->exit, "narrow (width 1, capacity 1) | wide (width 2, capacity 2)")
          ->check(CLI::IsMember({"narrow", "wide"}))
          ->capture_default_str();
      sub.add_option("--size", a->size, "side of the square room in m (more room for large n)")
          ->check(mrcr::cli::realIn(4, 1000))
          ->capture_default_str();
      sub.add_option("--exits", a->exits,
                     "number of exits, 1-8, each of the --exit width: wall centres south, north, west, "
                     "east, then south W/4, north 3W/4, west 3H/4, east H/4 (InstanceGenerator.hpp)")
          ->check(mrcr::cli::integerIn(1, mrcr::kMaxGeneratedExits))
          ->capture_default_str();
      sub.add_option("--obstacles,-m", a->obstacles,
                     "static obstacles: pillars and wall segments leaving corridors (ObstacleLayout.hpp)")
          ->check(mrcr::cli::integerIn(0, 256))
          ->capture_default_str();
      sub.add_option("-o,--output", a->output, "instance file to write")->required();
      return [a] { return runGenerate(*a); };
    }};

}  // namespace
