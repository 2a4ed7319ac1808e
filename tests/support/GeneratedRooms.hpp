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
// MODEL.md "Instance"); the objects are those of the one-exit room of the same seed.
inline Instance generatedRoomWithExits(LayoutKind kind, int n, std::uint64_t seed, int exits) {
  GeneratorOptions g;
  g.kind = kind;
  g.objects = n;
  g.seed = seed;
  g.exits = exits;
  return generateInstance(g).instance;
}

}  // namespace mrcr::test
