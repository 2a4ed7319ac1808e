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
// depend on the thread count. The trees are shared by all threads: every thread's descents meet
// the same nodes, and per-thread trees had each thread build (and look up in the cache) the same
// nodes again, which on the motion-bound rooms was most of the second thread's work
// (cluttered-n22-s1: 205k nodes for 2 threads, 125k for one). A node is published once, whole,
// through an atomic child pointer (release, read with acquire), and never changes or moves, so
// the descent takes no lock; a thread that finds a child missing builds it outside any lock and
// publishes it under the object's mutex unless another thread was first (both are equal).
// The last answer per object (below) stays per thread (enumerable_thread_specific).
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

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "engine/geometry/ConvexPolygon.hpp"
#include "engine/motion/MotionCostCache.hpp"

namespace mrcr {

enum class DpMotionMode { BlockerTree, Exact };

class SubsetDpMotion {
 private:
  // A node of an object's blocker tree: d(o, T) and its path's blockers. Immutable once
  // published, except that its children are published one by one. Nodes live in their tree's
  // blocks (below), `order` and `child` right behind the node.
  struct Node {
    std::uint64_t blockers;           // objects the node's path runs through
    double length;                    // d(o, T), +infinity if unreachable
    float trip;                       // the DP's trip time of `length` (tripTime), once per node
    std::uint32_t size;               // entries of `order` and `child`
    const std::int8_t* order;         // the blockers in order along the path
    std::atomic<const Node*>* child;  // per entry of `order`: node T + {order[i]}, null until built
  };
  // A node being built, before it is published (outside any lock).
  struct Draft {
    double length = 0;
    std::uint64_t blockers = 0;
    std::vector<std::int8_t> order;
  };
  // Nodes are carved from large blocks, never from the heap one by one: the cache allocates its
  // answers and certificate lists as the nodes are built, and a node's three heap blocks between
  // every two of them spread the lists the cache walks over four times the cache lines (10% more
  // time on cluttered-n22-s1, nearly all of it in the cache's lookups).
  struct Tree {
    std::atomic<const Node*> root{nullptr};
    std::mutex publishing;  // guards the blocks and the publication of a child
    std::vector<std::unique_ptr<std::byte[]>> blocks;
    std::byte* free = nullptr;  // the unused tail of the last block
    std::size_t left = 0;
    std::uint64_t nodes = 0;
  };
  static constexpr std::size_t kBlockBytes = std::size_t{1} << 16;

 public:
  // tripTime: the DP's trip time of a length (SubPlanModel::tripTime), computed once per node.
  SubsetDpMotion(MotionCostCache& cache, DpMotionMode mode, std::function<float(double)> tripTime);

  // One thread's memo; obtain it once per chunk of work with local().
  class Memo {
   public:
    // d(o, S) in metres for the objects of `present` standing (o's own bit is ignored);
    // +infinity when o cannot be reached. Inline for the hit on the last answer (below), which
    // answers nearly every query of a DP layer walked in colex order; the rest goes out of line.
    double length(int o, std::uint64_t present) {
      present &= ~(1ULL << o);
      if (tree_) {
        const Last& last = last_[2 * static_cast<std::size_t>(o)];
        if ((present & last.care) == last.key) return last.length;
      }
      return lengthMiss(o, present);
    }
    // The DP's trip time of d(o, S) (the owner's tripTime, +infinity when unreachable), kept
    // with each node and answer: the DP's division per changed length was a few per cent of it.
    float trip(int o, std::uint64_t present) {
      present &= ~(1ULL << o);
      if (tree_) {
        const Last& last = last_[2 * static_cast<std::size_t>(o)];
        if ((present & last.care) == last.key) return last.trip;
        lengthMiss(o, present);
        return last.trip;
      }
      return owner_->tripTime_(exact(o, present));
    }
    std::uint64_t nodes() const;

   private:
    friend class SubsetDpMotion;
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
      float trip = 0;
    };
    Memo(SubsetDpMotion& owner, int objects);
    double lengthMiss(int o, std::uint64_t present);  // `present` without o's bit
    double exact(int o, std::uint64_t present);

    SubsetDpMotion* owner_;
    bool tree_;                                 // BlockerTree mode (the owner's mode, kept here for the inline hit)
    std::vector<std::vector<Answer>> answers_;  // per object, Exact mode
    std::vector<Last> last_;                    // per object its last two answers, BlockerTree mode
    Draft draft_;                               // scratch of lengthMiss
  };

  Memo& local() { return memos_.local(); }
  // Nodes of the shared trees (or Exact answers of all threads).
  std::uint64_t answers() const;

 private:
  // The node of object o for T = `standing`, from one cache query.
  void build(int o, std::uint64_t standing, Draft& draft) const;
  // Publishes `draft` at `slot` (a child pointer or the root) unless another thread was first;
  // returns the node now there.
  const Node* publish(int o, std::atomic<const Node*>& slot, const Draft& draft);
  // The objects other than o whose inflated polygon `path` enters, in order along it.
  void pathBlockers(int o, const std::vector<Vec2>& path, std::vector<std::int8_t>& order, std::uint64_t& mask) const;

  MotionCostCache& cache_;
  DpMotionMode mode_;
  std::vector<ConvexPolygon> polygons_;
  std::function<float(double)> tripTime_;
  std::unique_ptr<Tree[]> trees_;  // per object (a mutex cannot live in a vector)
  tbb::enumerable_thread_specific<Memo> memos_;
};

}  // namespace mrcr
