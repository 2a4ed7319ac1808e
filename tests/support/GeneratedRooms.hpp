// The generator's rooms for tests that need the paper's instances rather than hand-made ones
// (instances/generator; MODEL.md "Defaults of the generator").
#pragma once
#include <cstdint>

#include "instances/generator/InstanceGenerator.hpp"

namespace mrcr::test {

inline Instance generatedRoom(LayoutKind kind, int n, std::uint64_t seed, ExitWidth exit = ExitWidth::Narrow) {
  return generateInstance({kind, n, seed, exit}).instance;
}

}  // namespace mrcr::test
