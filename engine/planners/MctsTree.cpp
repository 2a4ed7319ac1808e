#include "engine/planners/MctsTree.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <limits>

#include "engine/motion/ParallelRanges.hpp"

namespace mrcr {
namespace {

// UCB scores and mean makespans closer than this are ties (seeded random choice): rollouts of
// different branches often end with the same last trip, so exactly equal means are common.
constexpr double kTie = 1e-12;

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

MctsTree::MctsTree(const TimingModel& model, const InteractionFreeRollout& rollout, const DecisionState& root,
                   double exploration, std::uint64_t seed)
    : model_(model), rollout_(rollout), exploration_(exploration), rng_(seed) {
  Node r;
  r.state = root;
  r.depth = model.instance().size() - root.unassigned.count();
  r.best = kInf;
  r.worst = -kInf;
  r.exhausted = root.done();
  nodes_.push_back(std::move(r));
  maxDepth_ = nodes_[0].depth;
}

void MctsTree::iterate(const Termination* stop) {
  assert(!exhausted());
  ++iterations_;
  expand(select(), stop);
}

int MctsTree::select() {
  int x = 0;
  while (nodes_[x].expanded) {
    const Node& parent = nodes_[x];
    const double lnN = std::log(static_cast<double>(parent.visits));
    const double worst = nodes_[0].worst, span = worst - nodes_[0].best;
    int chosen = -1;
    double top = -kInf;
    std::uint64_t ties = 0;
    for (int c = parent.firstChild; c < parent.firstChild + parent.childCount; ++c) {
      const Node& child = nodes_[c];
      if (child.exhausted) continue;
      const double q = span > 0 ? (worst - mean(child)) / span : 1.0;
      const double ucb = q + exploration_ * std::sqrt(lnN / child.visits);
      if (ucb > top + kTie) {
        top = ucb;
        chosen = c;
        ties = 1;
      } else if (ucb >= top - kTie && rng_.below(++ties) == 0) {
        chosen = c;  // reservoir sampling: each tied child equally likely
      }
    }
    assert(chosen >= 0);  // an expanded node that is not exhausted has a child that is not
    x = chosen;
  }
  return x;
}

void MctsTree::expand(int x, const Termination* stop) {
  struct Child {
    TripPlan trip;
    DecisionState state;
    double makespan;  // exact if the state is complete, else the rollout estimate
  };
  DecisionState s = nodes_[x].state;
  std::vector<int> objects;
  std::vector<std::optional<Child>> slots;
  std::atomic<std::uint64_t> simulated{0};
  std::atomic<bool> abandoned{false};
  for (;;) {
    const int robot = s.nextRobot();
    objects.clear();
    s.unassigned.forEach([&](int o) { objects.push_back(o); });
    slots.assign(objects.size(), std::nullopt);
    parallelRanges(objects.size(), 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i != end; ++i) {
        if (stop && stop->expired()) {
          abandoned.store(true, std::memory_order_relaxed);
          return;
        }
        auto tp = model_.plan(s, robot, objects[i]);
        if (!tp || (!model_.lookahead() && tp->depart > s.release[robot])) continue;
        Child c{std::move(*tp), s, 0.0};
        model_.apply(c.state, c.trip);
        if (c.state.done()) {
          c.makespan = c.state.makespan;
        } else {
          c.makespan = rollout_.makespan(c.state, stop);
          if (std::isnan(c.makespan)) {  // the stop came during the rollout
            abandoned.store(true, std::memory_order_relaxed);
            return;
          }
          simulated.fetch_add(1, std::memory_order_relaxed);
        }
        if (std::isfinite(c.makespan)) slots[i] = std::move(c);
      }
    });
    if (abandoned.load()) {
      rollouts_ += simulated.load();
      return;
    }
    if (std::any_of(slots.begin(), slots.end(), [](const auto& c) { return c.has_value(); })) break;
    // Lookahead off and nothing reachable now: the robot idles until the next lift, inside this
    // node (it is not a decision). Otherwise nothing will ever change: a dead end.
    if (model_.lookahead() || !model_.idleUntilNextLift(s, robot)) {
      nodes_[x].expanded = nodes_[x].dead = true;
      nodes_[x].childCount = 0;
      rollouts_ += simulated.load();
      markExhausted(x);
      return;
    }
  }
  rollouts_ += simulated.load();
  nodes_[x].state = std::move(s);
  const int first = static_cast<int>(nodes_.size());
  const int depth = nodes_[x].depth + 1;
  for (auto& slot : slots) {
    if (!slot) continue;
    Node n;
    n.state = std::move(slot->state);
    n.trip = std::move(slot->trip);
    n.parent = x;
    n.depth = depth;
    n.visits = 1;
    n.sum = n.best = n.worst = slot->makespan;
    n.exhausted = n.state.done();
    nodes_.push_back(std::move(n));
  }
  Node& node = nodes_[x];
  node.expanded = true;
  node.firstChild = first;
  node.childCount = static_cast<int>(nodes_.size()) - first;
  created_ += node.childCount;
  maxDepth_ = std::max(maxDepth_, depth);
  for (int c = first; c < first + node.childCount; ++c) backPropagate(x, nodes_[c].sum);
  markExhausted(x);
}

void MctsTree::backPropagate(int from, double makespan) {
  for (int a = from; a >= 0; a = nodes_[a].parent) {
    Node& n = nodes_[a];
    ++n.visits;
    n.sum += makespan;
    n.best = std::min(n.best, makespan);
    n.worst = std::max(n.worst, makespan);
  }
}

// Re-derives `exhausted` and `dead` from the children, from x up to where nothing changes.
void MctsTree::markExhausted(int x) {
  for (int a = x; a >= 0; a = nodes_[a].parent) {
    Node& n = nodes_[a];
    if (n.childCount > 0) {
      bool allExhausted = true, allDead = true;
      for (int c = n.firstChild; c < n.firstChild + n.childCount; ++c) {
        allExhausted &= nodes_[c].exhausted;
        allDead &= nodes_[c].dead;
      }
      if (!allExhausted) return;
      n.dead = allDead;
    }
    n.exhausted = true;
  }
}

int MctsTree::rootActions() const {
  const Node& r = nodes_[0];
  int live = 0;
  for (int c = r.firstChild; c < r.firstChild + r.childCount; ++c) live += !nodes_[c].dead;
  return live;
}

std::optional<TripPlan> MctsTree::commit() {
  const Node& r = nodes_[0];
  int chosen = -1;
  std::uint64_t ties = 0;
  for (int c = r.firstChild; c < r.firstChild + r.childCount; ++c) {
    const Node& child = nodes_[c];
    if (child.dead) continue;
    if (chosen < 0 || child.visits > nodes_[chosen].visits ||
        (child.visits == nodes_[chosen].visits && mean(child) < mean(nodes_[chosen]) - kTie)) {
      chosen = c;
      ties = 1;
    } else if (child.visits == nodes_[chosen].visits && mean(child) <= mean(nodes_[chosen]) + kTie &&
               rng_.below(++ties) == 0) {
      chosen = c;
    }
  }
  if (chosen < 0) return std::nullopt;
  TripPlan trip = nodes_[chosen].trip;
  reRoot(chosen);
  return trip;
}

// Keeps the subtree of `child` only, laid out breadth-first so that children stay contiguous.
void MctsTree::reRoot(int child) {
  std::vector<Node> kept;
  kept.push_back(std::move(nodes_[child]));
  kept[0].parent = -1;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const int first = kept[i].firstChild, count = kept[i].childCount;  // indices into nodes_
    kept[i].firstChild = static_cast<int>(kept.size());
    for (int c = first; c < first + count; ++c) {
      kept.push_back(std::move(nodes_[c]));
      kept.back().parent = static_cast<int>(i);
    }
  }
  nodes_ = std::move(kept);
  maxDepth_ = 0;
  for (const auto& n : nodes_) maxDepth_ = std::max(maxDepth_, n.depth);
}

std::size_t MctsTree::bytesAfterExpansion() const {
  // A node's own size plus its state's and trip's vectors (release times, pending lifts, drop
  // bookings and path waits: each at most about one entry per robot).
  const std::size_t k = rootState().robots();
  const std::size_t perNode =
      sizeof(Node) + k * (sizeof(double) + sizeof(PendingLift) + sizeof(DropBooking) + sizeof(PathWait));
  const std::size_t after = nodes_.size() + rootState().unassigned.count();
  return 2 * after * perNode;  // vector growth may double the capacity
}

}  // namespace mrcr
