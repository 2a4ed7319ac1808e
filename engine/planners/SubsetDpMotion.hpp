// SubsetDpMotion: the motion costs d(o, S) of the subset DP (paper Sec. IV-B; MODEL.md
// "Reachable": from the nearest home when there are several exits) for present sets given as
// 64-bit masks. The DP asks about n 2^(n-1) of them, each
// (o, S) once, so the cache's care-mask keys cannot help: in clutter the care mask of a far
// object holds nearly every other object, and 4608 of 4608 queries were distinct keys for one
// object of cluttered-n14-s1 (with 47 distinct lengths among them). What the DP needs instead is
// the fact the model states: d(o, S) is monotone in S (more obstacles, never shorter), so
//   if T is a subset of S and the shortest path with only T standing is free in S, d(o, S) = d(o, T).
// Each object gets a blocker tree, canonical in S: the root is T = {} (d(o, {o}) and its path);
// a node T knows the objects its path runs through, in order along the path; for a query S it
// descends to T + {the first of them present in S}, until its path is free in S (the answer)
// or T alone leaves o unreachable (then so does S). A node is one oracle query (through the
// shared MotionCostCache) with a small present set; a query is a few mask tests per level.
// The answer depends only on S, never on which queries came first, so the DP's result does not
// depend on the thread count. Per thread one set of trees (enumerable_thread_specific): no locks
// on the hot path; the trees of different threads are equal node for node.
//
// Exactness: the oracle approximates the grasp band (ApproachSearch), so its d is not exactly
// monotone (cluttered-n14-s1, object 5: d(o, S = 0x2bdf) = 8.3992 m but d(o, S - {8}) = 8.5210 m).
// Measured against the oracle's own d(o, S) over every query of the DP (cluttered, seed 1):
// n = 14: 0.9% of queries differ, n = 16: none, n = 18: 1.7%, n = 20: 1.3% (a sample); the tree
// is then longer by 1.4% on average, 6.6% at most, and it never differed in reachability. That
// only moves the DP's estimate, which is approximate anyway: the plan is rebuilt with the
// oracle's d through the TimingModel. Mode Exact (option motion=exact) asks the cache for every
// (o, S) instead: exact, and slow beyond about 14 objects in clutter.
#pragma once
#include <tbb/enumerable_thread_specific.h>

#include <cstdint>
#include <vector>

#include "engine/geometry/ConvexPolygon.hpp"
#include "engine/motion/MotionCostCache.hpp"

namespace mrcr {

enum class DpMotionMode { BlockerTree, Exact };

class SubsetDpMotion {
 public:
  SubsetDpMotion(MotionCostCache& cache, DpMotionMode mode);

  // One thread's memo; obtain it once per chunk of work with local().
  class Memo {
   public:
    // d(o, S) in metres for the objects of `present` standing (o's own bit is ignored);
    // +infinity when o cannot be reached. Inline for the hit on the last answer (below), which
    // answers nearly every query of a DP layer walked in colex order; the rest goes out of line.
    double length(int o, std::uint64_t present) {
      present &= ~(1ULL << o);
      if (tree_) {
        const Last& last = last_[o];
        if ((present & last.care) == last.key) return last.length;
      }
      return lengthMiss(o, present);
    }
    std::uint64_t nodes() const;

   private:
    friend class SubsetDpMotion;
    struct Node {
      std::uint64_t blockers = 0;       // objects the node's path runs through
      std::vector<std::int8_t> order;   // the same, in order along the path
      std::vector<std::int32_t> child;  // per entry of `order`: node T + {order[i]}, -1 until built
      double length = 0;                // d(o, T), +infinity if unreachable
    };
    struct Answer {  // Exact mode: one cache answer, valid where (S & care) == key
      std::uint64_t care, key;
      double length;
    };
    // Per object, the last tree answer and the set G of the objects that decided its descent:
    // at each inner node the blockers along the path up to the first present one, at the leaf
    // all of its blockers. A query S' with (S' & G) == (S & G) takes the same branch at every one
    // of those nodes and ends at the same leaf, so its answer is equal without the descent. The
    // DP walks each layer in colex order, in which neighbouring sets mostly differ outside G.
    struct Last {
      std::uint64_t care = 0, key = ~0ULL;  // key ~0: nothing kept yet (a key is a subset of care)
      double length = 0;
    };
    Memo(const SubsetDpMotion& owner, int objects);
    double lengthMiss(int o, std::uint64_t present);  // `present` without o's bit
    std::int32_t build(int o, std::uint64_t standing);
    double exact(int o, std::uint64_t present);

    const SubsetDpMotion* owner_;
    bool tree_;                                 // BlockerTree mode (the owner's mode, kept here for the inline hit)
    std::vector<std::vector<Node>> trees_;      // per object; node 0 is the root
    std::vector<std::vector<Answer>> answers_;  // per object, Exact mode
    std::vector<Last> last_;                    // per object, BlockerTree mode
  };

  Memo& local() { return memos_.local(); }
  // Tree nodes (or Exact answers) held by all threads together.
  std::uint64_t answers() const;

 private:
  // The objects other than o whose inflated polygon `path` enters, in order along it.
  void pathBlockers(int o, const std::vector<Vec2>& path, std::vector<std::int8_t>& order, std::uint64_t& mask) const;

  MotionCostCache& cache_;
  DpMotionMode mode_;
  std::vector<ConvexPolygon> polygons_;
  tbb::enumerable_thread_specific<Memo> memos_;
};

}  // namespace mrcr
