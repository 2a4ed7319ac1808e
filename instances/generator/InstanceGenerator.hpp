// InstanceGenerator: `mrcr generate`. Random, feasible instances of the paper's two test
// environments (Sec. V, Fig. 7), `scattered` and `cluttered`, plus `pile` (the cluttered rooms of
// earlier releases, kept so earlier results can be reproduced); ObjectLayouts.hpp says what each
// kind draws (pile count, spread, placement) and LayoutSampling.hpp the object sizes. Rooms
// have the defaults of MODEL.md ("Defaults of the
// generator": W = H = 10, r = 0.3, v = 1, one south exit at offset 5, narrow = width 1.0 and
// capacity 1, wide = width 2.0 and capacity 2). The same options give the same instance, byte for
// byte, on every machine: all randomness is Xoshiro256 with hand-written sampling. With
// `obstacles` > 0 each attempt first draws the static obstacles (ObstacleLayout.hpp), then the
// objects around them; feasibility is checked with the obstacles standing.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/motion/MotionResult.hpp"

namespace mrcr {

enum class LayoutKind { Scattered, Cluttered, Pile };
enum class ExitWidth { Narrow, Wide };

struct GeneratorOptions {
  LayoutKind kind = LayoutKind::Cluttered;
  int objects = 10;
  std::uint64_t seed = 1;
  ExitWidth exit = ExitWidth::Narrow;
  // Side of the square room (m). MODEL.md's default is 10; scaling studies with many objects
  // (greedy at n = 200) need more floor. The exit stays at the middle of the south wall and the
  // pick and drop times stay W / (2 v), as in the paper's Sec. V.
  double size = 10;
  // Exits (1 to kMaxGeneratedExits), all of the width and capacity `exit` says, placed by
  // exitPlacement(). The objects do not depend on it: the same seed draws the same layout, and a
  // layout is kept only if every object lies at least kExtraHomeClearance from every further
  // home and the room can be cleared from each home alone (so robots starting at any exit can
  // work, whatever k is).
  int exits = 1;
  // Static obstacles (MODEL.md "Static obstacles"): pillars and wall segments drawn by the rule
  // of ObstacleLayout.hpp before the objects, 0 to 256 (the loader's cap). 0 draws nothing, so
  // rooms without obstacles are the bytes they always were.
  int obstacles = 0;
};

inline constexpr int kMaxGeneratedExits = 8;
inline constexpr double kExtraHomeClearance = 1.0;  // m between an object and a home of exit >= 1

// The generator's placement rule for exit e (0-based) of a W x H room: the wall centres first,
// south (as MODEL.md's default exit), north, west, east; then the quarter points, south at W/4,
// north at 3W/4, west at 3H/4, east at H/4 (each wall's second gap on the side away from its
// neighbour's, so that no two gaps overlap in rooms of at least 8 m).
Exit exitPlacement(int e, double width, double height, ExitWidth kind);

// Throw InputError for names other than scattered|cluttered|pile and narrow|wide.
LayoutKind layoutKindFromString(const std::string& s);
ExitWidth exitWidthFromString(const std::string& s);

// "cluttered-n12-s3", plus "-wide" for the wide exit, "-w30" for a 30 m room, "-m4" for four
// static obstacles and "-e4" for 4 exits (the sweeps' file names, RunGrid.cpp); "pile-n12-s3" for
// kind pile (whose rooms equal those that earlier releases named "cluttered-n12-s3", name aside).
std::string layoutKindName(LayoutKind kind);
std::string generatedInstanceName(const GeneratorOptions& options);

struct GeneratedInstance {
  Instance instance;
  // Per object: reachable from some home with every object present (startReachable).
  std::vector<bool> reachable_at_start;
  int attempts = 0;  // layouts sampled until one was feasible
};

// Samples layouts until one passes clearableByGreedyRemoval. Throws InputError when `objects`
// is out of range or no feasible layout turns up (too many objects for the room).
GeneratedInstance generateInstance(const GeneratorOptions& options);

}  // namespace mrcr
