// MotionCostCache: the lazy, shared motion-cost cache every planner queries.
// Filled on first request; safe under concurrent use from TBB tasks; one entry answers every
// present set S' that agrees with the computed S on the entry's `care` mask, so a search that
// visits millions of sets computes only the few geometrically distinct answers.
// Several exits (MODEL.md "Instance"): answers are kept per (object, exit), so a one-exit instance
// keys, hashes and stores exactly as before; returns to a chosen home are cached beside them.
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

  // d(o, S) from the home of `exit`. The reference stays valid for the cache's lifetime. Equal to
  // oracle().compute(o, S, exit) in reachability and length (bit for bit).
  const MotionResult& query(int o, const ObjectSet& present, int exit = 0);

  // MODEL.md "Reachable": d(o, S) from the nearest home, and that home's exit (the lowest exit
  // on ties). Unreachable from every home: exit 0's answer.
  struct Nearest {
    const MotionResult* answer;
    int exit;
  };
  Nearest queryNearest(int o, const ObjectSet& present);

  // The return of a trip whose approach was `approach` (an answer of this cache for object o):
  // the shortest path from its grasp point to the home of `exit` among the objects `present`
  // after the lift (o's bit ignored). Equal to oracle().computeReturn(o, approach.grasp, S, exit).
  const MotionResult& queryReturn(const MotionResult& approach, int o, const ObjectSet& present, int exit);

  struct Stats {
    std::uint64_t hits = 0, misses = 0;
    double miss_seconds = 0;  // total time spent computing misses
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
