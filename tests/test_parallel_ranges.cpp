// parallelRanges (engine/motion/ParallelRanges.hpp): every index once, nested and concurrent calls,
// the serial fallback when every slot is taken, and exceptions. TSan runs these ([parallel]).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <thread>
#include <vector>

#include "engine/motion/ParallelRanges.hpp"

using namespace mrcr;

namespace {

// Sums 1 + the nested sums over `depth` levels of loops of `width` indices, each level its own call.
std::size_t nestedCount(int depth, std::size_t width) {
  if (depth == 0) return 1;
  std::vector<std::size_t> parts(width, 0);
  parallelRanges(width, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) parts[i] = nestedCount(depth - 1, width);
  });
  std::size_t sum = 0;
  for (const std::size_t p : parts) sum += p;
  return sum;
}

}  // namespace

TEST_CASE("parallelRanges covers every index once, for any count and grain", "[parallel]") {
  for (const std::size_t count :
       {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}, std::size_t{65537}})
    for (const std::size_t grain : {std::size_t{0}, std::size_t{1}, std::size_t{64}, std::size_t{100000}}) {
      std::vector<int> hits(count, 0);
      std::atomic<std::size_t> calls{0};
      std::atomic<bool> badRange{false};  // Catch2's assertions are not thread-safe: checked after the loop
      parallelRanges(count, grain, [&](std::size_t begin, std::size_t end) {
        if (begin >= end || end > count) badRange.store(true, std::memory_order_relaxed);
        for (std::size_t i = begin; i != end && i < count; ++i) ++hits[i];
        calls.fetch_add(1, std::memory_order_relaxed);
      });
      CHECK_FALSE(badRange.load());
      std::size_t once = 0;
      for (std::size_t i = 0; i < count; ++i) once += hits[i] == 1;
      CHECK(once == count);
      CHECK((count == 0 ? calls.load() == 0 : calls.load() >= 1));
    }
}

TEST_CASE("parallelRanges nests deeper than its slots, and runs from several threads at once", "[parallel]") {
  // 2^8 leaves: every level holds a slot while its children run.
  CHECK(nestedCount(8, 2) == 256);
  // 70 levels of one index each: more than the 64 slots, so the innermost levels run serially.
  CHECK(nestedCount(70, 1) == 1);
  std::size_t heldInside = 0;
  parallelRanges(1, 1, [&](std::size_t, std::size_t) { heldInside = detail::parallelRangesSlotsInUse(); });
  CHECK(heldInside == 1);
  CHECK(detail::parallelRangesSlotsInUse() == 0);
  std::vector<std::size_t> results(4, 0);
  std::vector<std::thread> threads;
  threads.reserve(results.size());
  for (std::size_t& result : results) threads.emplace_back([&result] { result = nestedCount(5, 3); });
  for (auto& th : threads) th.join();
  for (const std::size_t r : results) CHECK(r == 243);
}

TEST_CASE("parallelRanges rethrows a body's exception and frees its slot", "[parallel]") {
  REQUIRE(detail::parallelRangesSlotsInUse() == 0);
  for (int round = 0; round < 100; ++round)
    CHECK_THROWS_AS(parallelRanges(100, 1,
                                   [](std::size_t begin, std::size_t) {
                                     if (begin == 0) throw std::runtime_error("body failed");
                                   }),
                    std::runtime_error);
  CHECK(detail::parallelRangesSlotsInUse() == 0);
}
