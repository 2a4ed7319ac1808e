// The generator's rooms for tests that need the paper's instances rather than hand-made ones
// (instances/generator; MODEL.md "Defaults of the generator").
#pragma once
#include <cstdint>

#include "instances/generator/InstanceGenerator.hpp"

namespace mrcr::test {

inline Instance generatedRoom(LayoutKind kind, int n, std::uint64_t seed, ExitWidth exit = ExitWidth::Narrow) {
  return generateInstance({kind, n, seed, exit}).instance;
}

// A generated room with `exits` narrow exits, placed by the generator's rule (exitPlacement();
// MODEL.md "Instance"), `obstacles` static obstacles and side `size`.
inline Instance generatedRoomWith(LayoutKind kind, int n, std::uint64_t seed, int exits = 1, int obstacles = 0,
                                  double size = 10) {
  GeneratorOptions g;
  g.kind = kind;
  g.objects = n;
  g.seed = seed;
  g.size = size;
  g.exits = exits;
  g.obstacles = obstacles;
  return generateInstance(g).instance;
}

// The objects are those of the one-exit room of the same seed.
inline Instance generatedRoomWithExits(LayoutKind kind, int n, std::uint64_t seed, int exits) {
  return generatedRoomWith(kind, n, seed, exits);
}

}  // namespace mrcr::test
