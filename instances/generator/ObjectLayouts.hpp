// Random object layouts of the two kinds of test environment of the paper (Sec. V, Fig. 7):
// "scattered" (objects dispersed, isolated from each other) and "cluttered" (objects sampled
// close to each other, in piles whose inner objects cannot be reached until outer ones go).
// A layout is only geometry: feasibility is checked by the generator with the motion oracle.
#pragma once
#include <optional>
#include <vector>

#include "engine/model/Instance.hpp"
#include "instances/generator/Xoshiro256.hpp"

namespace mrcr {

// Object shape ranges (metres): small boxes a robot of radius 0.3 can carry.
inline constexpr double kMinLength = 0.3, kMaxLength = 0.8;
inline constexpr double kMinWidth = 0.15, kMaxWidth = 0.4;

// n objects with ids 0..n-1 in `room` (whose objects are ignored), or nullopt when the sampler
// ran out of tries (the caller resamples). Both kinds keep every object away from the home so a
// robot can always leave it.
std::optional<std::vector<Object>> sampleScatteredLayout(const Instance& room, int n, Xoshiro256& rng);
std::optional<std::vector<Object>> sampleClutteredLayout(const Instance& room, int n, Xoshiro256& rng);

}  // namespace mrcr
