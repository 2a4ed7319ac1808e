// MctsTree: the search tree of the paper's MCTS (Sec. IV-D) over decision states.
// A node is a DecisionState; its children are the trips of the robot that decides next
// (DecisionState::nextRobot) for each object it can take, timed exactly by TimingModel (with
// lookahead off only objects reachable now; a robot with none idles until the next lift, which
// is not a decision and happens inside the node). One iteration:
//  - selection: from the root, descend to the child of greatest
//        UCB = q + c * sqrt(ln N / n),   q = (worst - mean) / (worst - best)   (q = 1 if worst = best)
//    where mean is the child's average rollout makespan, best/worst the least/greatest rollout
//    makespan in the current tree (so q lies in [0,1] and is 1 for the best: we minimise), n the
//    child's visits (rollouts below it), N the parent's, c the exploration constant. Children
//    whose subtree is exhausted (all leaves complete or dead) are skipped; ties go to a seeded
//    random one;
//  - expansion: all children of the selected leaf are created at once, as in the paper;
//  - simulation: each new child gets one InteractionFreeRollout (evaluated in parallel with TBB:
//    the results land in fixed slots, so the tree does not depend on the thread count);
//  - back-propagation: each rollout makespan is added to every ancestor.
// commit() takes the most visited child of the root as the next action and re-roots there,
// keeping its subtree and statistics (compacted, so memory stays that of the live tree).
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/model/Termination.hpp"
#include "engine/planners/InteractionFreeRollout.hpp"
#include "engine/timing/TimingModel.hpp"

namespace mrcr {

// splitmix64 (Steele, Lea & Flood 2014): a tiny, well-mixed, seedable generator; all the tree
// needs is reproducible tie-breaking, for which std::mt19937's 5 kB state is out of proportion.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n), n > 0 (the modulo bias is below 2^-50 for any tie count we meet).
  std::uint64_t below(std::uint64_t n) { return next() % n; }

 private:
  std::uint64_t state_;
};

class MctsTree {
 public:
  MctsTree(const TimingModel& model, const InteractionFreeRollout& rollout, const DecisionState& root,
           double exploration, std::uint64_t seed);

  // One select / expand / simulate / back-propagate round. Requires !exhausted(). A `stop` that
  // expires during the round abandons its expansion (the tree is left as it was): one expansion
  // runs a rollout per child, which on large rooms takes far longer than any time limit's slack.
  void iterate(const Termination* stop = nullptr);

  const DecisionState& rootState() const { return nodes_[0].state; }
  bool rootExpanded() const { return nodes_[0].expanded; }
  // True when more iterations cannot change anything: every leaf is a complete plan or a dead end.
  bool exhausted() const { return nodes_[0].exhausted; }
  // Actions at the root that lead somewhere (not dead ends); meaningful once it is expanded.
  int rootActions() const;
  // Levels below the root holding nodes (the root's own expansion makes level 1).
  int depth() const { return maxDepth_ - nodes_[0].depth; }

  // The trip of the root's most visited live child (ties: lower mean makespan, then seeded
  // random), after which that child is the root. nullopt if the root has no live child.
  std::optional<TripPlan> commit();

  std::size_t liveNodes() const { return nodes_.size(); }
  // What one more expansion may add at most, for Termination::memoryAllows.
  std::size_t bytesAfterExpansion() const;
  std::uint64_t iterations() const { return iterations_; }
  std::uint64_t rollouts() const { return rollouts_; }
  std::uint64_t nodesCreated() const { return created_; }

 private:
  struct Node {
    DecisionState state;
    TripPlan trip;  // the edge from the parent (unused at the root)
    int parent = -1;
    int firstChild = 0, childCount = 0;  // children are contiguous in nodes_
    int depth = 0;                       // objects assigned in `state`
    std::uint32_t visits = 0;
    double sum = 0;              // of the rollout makespans below (and at) this node
    double best = 0, worst = 0;  // least / greatest of them
    bool expanded = false;
    bool exhausted = false;  // complete, dead, or every child exhausted
    bool dead = false;       // no complete plan below: never selected nor committed
  };

  int select();
  void expand(int x, const Termination* stop);
  void backPropagate(int from, double makespan);
  void markExhausted(int x);
  double mean(const Node& n) const { return n.sum / n.visits; }
  void reRoot(int child);

  const TimingModel& model_;
  const InteractionFreeRollout& rollout_;
  double exploration_;
  SplitMix64 rng_;
  std::vector<Node> nodes_;  // nodes_[0] is the root
  int maxDepth_ = 0;
  std::uint64_t iterations_ = 0, rollouts_ = 0, created_ = 1;
};

}  // namespace mrcr
