// MotionCostCache: the lazy, shared motion-cost cache every planner queries.
// Filled on first request; safe under concurrent use from TBB tasks; one entry answers every
// present set S' that agrees with the computed S on the entry's `care` mask, so a search that
// visits millions of sets computes only the few geometrically distinct answers.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>

#include "engine/motion/MotionOracle.hpp"

namespace mrcr {

class MotionCostCache {
 public:
  explicit MotionCostCache(const MotionOracle& oracle);
  ~MotionCostCache();
  MotionCostCache(const MotionCostCache&) = delete;
  MotionCostCache& operator=(const MotionCostCache&) = delete;

  const MotionOracle& oracle() const { return oracle_; }
  const Instance& instance() const { return oracle_.instance(); }

  // d(o, S). The reference stays valid for the cache's lifetime. Equal to oracle().compute(o, S)
  // in reachability and length (bit for bit).
  const MotionResult& query(int o, const ObjectSet& present);

  struct Stats {
    std::uint64_t hits = 0, misses = 0;
    double miss_seconds = 0;        // total time spent computing misses
    std::uint64_t entries = 0;
    double hitRate() const { return hits + misses ? double(hits) / double(hits + misses) : 0.0; }
  };
  Stats stats() const;

 private:
  const MotionOracle& oracle_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrcr
