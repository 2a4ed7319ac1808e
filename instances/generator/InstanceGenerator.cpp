// InstanceGenerator: random feasible instances (InstanceGenerator.hpp; paper Sec. V).
#include "instances/generator/InstanceGenerator.hpp"

#include <cstdio>

#include "engine/model/InputError.hpp"
#include "engine/model/ObjectSet.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/Blocking.hpp"
#include "instances/generator/ObjectLayouts.hpp"
#include "instances/generator/ObstacleLayout.hpp"
#include "instances/io/InstanceChecks.hpp"

namespace mrcr {

namespace {

// Layouts to sample before giving up. A layout fails when its sampler jams or some object can
// never be reached; at the densities of the paper's experiments this happens rarely.
constexpr int kMaxAttempts = 200;
// The loader's cap on static obstacles (InstanceIO.cpp), so that every generated file loads.
constexpr int kMaxGeneratedObstacles = 256;

Instance emptyRoom(const GeneratorOptions& options) {
  Instance room;
  room.name = generatedInstanceName(options);
  room.width = options.size;
  room.height = options.size;
  room.robot.radius = 0.3;
  room.robot.max_speed = 1.0;
  room.robot.pick_time = room.width / (2 * room.robot.max_speed);  // paper Sec. V
  room.robot.drop_time = room.robot.pick_time;
  room.robot.reach = 0.1;
  for (int e = 0; e < options.exits; ++e) room.exits.push_back(exitPlacement(e, room.width, room.height, options.exit));
  return room;
}

// The homes of exits 1.. are not known to the layout samplers (they keep clear of exit 0's
// home only); a layout crowding one of them is drawn again.
bool clearOfExtraHomes(const Instance& in) {
  for (int e = 1; e < in.exitCount(); ++e)
    for (const Object& o : in.objects)
      if (o.distanceTo(in.home(e)) < kExtraHomeClearance) return false;
  return true;
}

// "30", "12.5": the shortest decimal that reads back as the same size.
std::string formatSize(double size) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", size);
  return buffer;
}

std::optional<std::vector<Object>> sampleLayout(LayoutKind kind, const Instance& room, int n, Xoshiro256& rng) {
  switch (kind) {
    case LayoutKind::Scattered: return sampleScatteredLayout(room, n, rng);
    case LayoutKind::Cluttered: return sampleClutteredLayout(room, n, rng);
    case LayoutKind::Pile: return samplePileLayout(room, n, rng);
  }
  return std::nullopt;
}

}  // namespace

Exit exitPlacement(int e, double width, double height, ExitWidth kind) {
  static constexpr Side kSides[] = {Side::South, Side::North, Side::West, Side::East};
  // Offsets as fractions of the wall's length, in the order of the rule above.
  static constexpr double kAlong[] = {0.5, 0.5, 0.5, 0.5, 0.25, 0.75, 0.75, 0.25};
  Exit x;
  x.side = kSides[e % 4];
  const double wall = (x.side == Side::South || x.side == Side::North) ? width : height;
  x.offset = wall * kAlong[e % kMaxGeneratedExits];
  x.width = kind == ExitWidth::Wide ? 2.0 : 1.0;
  x.capacity = kind == ExitWidth::Wide ? 2 : 1;
  return x;
}

LayoutKind layoutKindFromString(const std::string& s) {
  if (s == "scattered") return LayoutKind::Scattered;
  if (s == "cluttered") return LayoutKind::Cluttered;
  if (s == "pile") return LayoutKind::Pile;
  throw InputError("--kind: expected scattered, cluttered or pile, got '" + s + "'");
}

ExitWidth exitWidthFromString(const std::string& s) {
  if (s == "narrow") return ExitWidth::Narrow;
  if (s == "wide") return ExitWidth::Wide;
  throw InputError("--exit: expected narrow or wide, got '" + s + "'");
}

std::string layoutKindName(LayoutKind kind) {
  switch (kind) {
    case LayoutKind::Scattered: return "scattered";
    case LayoutKind::Cluttered: return "cluttered";
    case LayoutKind::Pile: return "pile";
  }
  return "scattered";
}

std::string generatedInstanceName(const GeneratorOptions& options) {
  return layoutKindName(options.kind) + "-n" + std::to_string(options.objects) + "-s" + std::to_string(options.seed) +
         (options.exit == ExitWidth::Wide ? "-wide" : "") +
         (options.size != 10 ? "-w" + formatSize(options.size) : std::string()) +
         (options.obstacles > 0 ? "-m" + std::to_string(options.obstacles) : std::string()) +
         (options.exits != 1 ? "-e" + std::to_string(options.exits) : std::string());
}

GeneratedInstance generateInstance(const GeneratorOptions& options) {
  if (!(options.size >= 4 && options.size <= 1000))
    throw InputError("--size: must be in [4, 1000] m, got " + formatSize(options.size));
  if (options.objects < 1) throw InputError("--objects: must be at least 1, got " + std::to_string(options.objects));
  if (options.exits < 1 || options.exits > kMaxGeneratedExits)
    throw InputError("--exits: must be in [1, " + std::to_string(kMaxGeneratedExits) + "], got " +
                     std::to_string(options.exits));
  if (options.exits > 4 && options.size < 8)
    throw InputError("--exits: more than 4 exits need a room of at least 8 m (--size), got " +
                     formatSize(options.size));
  if (options.obstacles < 0 || options.obstacles > kMaxGeneratedObstacles)
    throw InputError("--obstacles: must be in [0, " + std::to_string(kMaxGeneratedObstacles) + "], got " +
                     std::to_string(options.obstacles));
  const Instance empty = emptyRoom(options);
  // The exit width does not enter the stream: narrow and wide instances of one seed have the
  // same objects, so the two exits can be compared on equal rooms.
  Xoshiro256 rng(options.seed);
  for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
    Instance room = empty;
    if (options.obstacles > 0) {
      auto obstacles = sampleObstacleLayout(empty, options.obstacles, rng);
      if (!obstacles) continue;
      room.obstacles = std::move(*obstacles);
    }
    auto objects = sampleLayout(options.kind, room, options.objects, rng);
    if (!objects) continue;
    GeneratedInstance out;
    out.instance = room;
    out.instance.objects = std::move(*objects);
    // The layout samplers promise these rules; checking costs nothing next to the oracle and
    // guarantees that every generated file loads.
    if (!clearOfExtraHomes(out.instance)) continue;
    checkInstanceRules(out.instance, out.instance.name);
    const MotionOracle oracle(out.instance);
    bool clearable = true;
    for (int e = 0; e < out.instance.exitCount() && clearable; ++e) clearable = clearableByGreedyRemoval(oracle, e);
    if (!clearable) continue;
    out.reachable_at_start = startReachable(oracle);
    out.attempts = attempt;
    return out;
  }
  throw InputError(generatedInstanceName(options) + ": no feasible layout in " + std::to_string(kMaxAttempts) +
                   " attempts (too many objects for the room?)");
}

}  // namespace mrcr
