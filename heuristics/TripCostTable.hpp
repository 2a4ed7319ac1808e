// TripCostTable: the several-exit T1's memo of trip costs keyed by the care mask (SeveralExitDp.hpp,
// CareMask.hpp): c(o, R, a, .) depends on R only through R & care, so one table per (object,
// departure exit) indexed by R restricted to `keys` answers nearly every lookup with four byte
// reads and one load.
#pragma once

#include <array>
#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>

namespace mrcr {

// The costs c(o, R, a, b) of one (object o, departure exit a) for every return exit b, valid for
// every R that agrees with the R they were computed at on `keys`. Entries are NaN until filled;
// two threads may fill the same entry, with equal values (both come from the same cache answers).
struct TripCostTable {
  using Mask = std::uint64_t;
  Mask keys = 0;
  bool tabled = true;                                         // false: too many keys, every lookup asks the cache
  std::atomic<Mask> wanted{0};                                // care bits seen outside `keys` during the current layer
  std::array<std::array<std::uint32_t, 256>, 4> byteIndex{};  // pext(R, keys) byte by byte
  std::unique_ptr<std::atomic<double>[]> cost;                // (2^|keys|) x E

  std::size_t index(Mask r) const {
    return byteIndex[0][r & 255] + byteIndex[1][(r >> 8) & 255] + byteIndex[2][(r >> 16) & 255] +
           byteIndex[3][(r >> 24) & 255];
  }
  std::size_t bytes(int exits) const { return tabled ? (std::size_t{1} << std::popcount(keys)) * exits * 8 : 0; }

  void rebuild(Mask k, int exits) {
    keys = k;
    int below = 0;
    for (int byte = 0; byte < 4; ++byte) {
      const Mask part = (keys >> (8 * byte)) & 255;
      for (std::uint32_t x = 0; x < 256; ++x) {
        std::uint32_t packed = 0;
        int pos = 0;
        for (Mask m = part; m; m &= m - 1, ++pos)
          if (x >> std::countr_zero(m) & 1) packed |= 1U << pos;
        byteIndex[byte][x] = packed << below;
      }
      below += std::popcount(part);
    }
    const std::size_t size = (std::size_t{1} << std::popcount(keys)) * exits;
    cost = std::make_unique<std::atomic<double>[]>(size);
    for (std::size_t i = 0; i < size; ++i)
      cost[i].store(std::numeric_limits<double>::quiet_NaN(), std::memory_order_relaxed);
  }
};

}  // namespace mrcr
