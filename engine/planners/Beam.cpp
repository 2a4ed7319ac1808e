// beam: beam search over the model's decision epochs (parallel/DecisionSuccessors.hpp, the graph
// astar searches, paper Sec. IV-A), ranked by A*'s admissible f (heuristics/SearchHeuristic.hpp).
// Each layer holds the `width` states of least f among the children of the layer before (one
// decision deeper), duplicates removed; the least makespan of any goal reached is the plan.
// Why: as astar's seed. A* must expand every state with f below the optimum whatever its
// incumbent, but it also stores every generated state with f below the incumbent, and on the
// scattered rooms most of those are never expanded: scattered-n23-s1 expands 1.32 M states and
// stores 5.14 M with dp's plan as incumbent (0.6 % above the optimum), 3.12 M with the optimum
// itself, and its search takes a sixth less time. The heuristic's f is within 1e-6 of the
// optimum there at the root, so following the least f finds near-optimal plans where greedy and
// the subset DP (Sec. IV-B), which rank by other costs, stop 0.6-3 % short.
// Cost: about n * width * (successors per state) timing-model plans and estimates; the width is
// the knob. Not exact: status `solved` means a plan was found. Its strength is the f it ranks by:
// for k = 2 that includes the exact two-robot partition (heuristics/PartitionBound.hpp); for more
// robots the bound is looser and the beam can end behind greedy (instances/large/
// scattered-n100-s1-w20, k = 5: 1068 s against greedy's 1032 s, which is why astar keeps greedy
// among its seeds).
//
// Threads: with --threads > 1 each layer's states are expanded, and its shortlist refined, on
// every thread (the timing model and the bounds keep their memos per thread); the serial pass
// between them keeps the beam, and its plan, the same on every thread count. So astar runs it
// before its search on all threads rather than beside the search on one.
//
// Options (`--option KEY=VALUE`; declared by BeamOptions::schema below, `mrcr planners beam`):
//   width      integer >= 1, default 100: states kept per layer. 100 found the optimum of
//              scattered-n22-s2, -n23-s1 and -n25-s1 and of cluttered-n22-s1 and -n24-s1 (all
//              k = 2), 1000 did no better but on cluttered-n25-s1 (287.15 against 287.19 s).
//   heuristic  bounds (default) | machines | paper | blind: the f that ranks them
//              (heuristics/SearchHeuristic.hpp); `bounds` refines each kept state's f.
#include <algorithm>
#include <limits>
#include <unordered_set>
#include <vector>

#include "engine/motion/ParallelRanges.hpp"
#include "engine/planner/Planner.hpp"
#include "engine/planner/PlannerStats.hpp"
#include "heuristics/LowerBounds.hpp"
#include "heuristics/SearchHeuristic.hpp"
#include "parallel/DecisionSuccessors.hpp"
#include "parallel/StateCodec.hpp"

namespace mrcr {
namespace {

struct BeamOptions {
  long long width;
  std::string heuristic;
  static OptionSchema schema() {
    std::vector<std::string> names;
    for (const auto& h : heuristicRegistry()) names.push_back(h.name);
    return {
        OptionSpec::integer("width", 100, 1, 10'000'000, "states kept per layer"),
        OptionSpec::oneOf("heuristic", "bounds", names, "admissible f that ranks the states"),
    };
  }
  explicit BeamOptions(const PlannerOptions& o) : width(o.integer("width")), heuristic(o.text("heuristic")) {}
};

struct BeamStats {
  std::uint64_t layers = 0, generated = 0, kept = 0;
  template <class F>
  void fields(F&& f) const {
    f("layers", layers);
    f("generated", generated);
    f("kept", kept);
  }
};

// A state of a layer: where it came from (its parent's index in the layer before, the action).
struct Node {
  DecisionState state;
  double f;
  int parent;
  int action;
};

// A child as generated, before the layer's serial pass: a goal's f is its makespan, and a child
// already pruned on its f keeps no state.
struct Child {
  DecisionState state;
  double f;
  int action;
  bool goal;
};

struct EncodingHash {
  std::size_t operator()(const std::vector<std::uint64_t>& w) const { return StateCodec::hash(w.data(), w.size()); }
};

class BeamPlanner final : public Planner {
 public:
  SolveResult solve(const Problem& problem, const SolveRequest& request, const PlannerOptions& options,
                    const Termination& term) override {
    const BeamOptions opt(options);
    const TripTimeBounds bounds(problem.motion);
    const SearchHeuristic heuristic = makeHeuristic(opt.heuristic, bounds);
    const TimingModel model(problem.motion, request.lookahead);
    const DecisionSuccessors successors(model);
    const StateCodec codec(request.robots, problem.instance.size(), problem.instance.robot.drop_time,
                           problem.instance.exitCount());
    const auto width = static_cast<std::size_t>(opt.width);

    SolveResult result;
    BeamStats stats;
    std::vector<Node> layer{{model.initialState(request.robots), 0.0, -1, 0}};
    layer[0].f = heuristic.estimate(layer[0].state);
    if (layer[0].state.done()) return result;
    // Per layer, each kept state's (parent, action): the goal's decisions are read back from them.
    std::vector<std::vector<std::pair<int, int>>> history;
    double best = std::numeric_limits<double>::infinity();
    std::vector<int> bestActions;
    std::vector<Node> children;
    std::vector<std::vector<Child>> generated;  // per state of the layer, its children in order
    std::unordered_set<std::vector<std::uint64_t>, EncodingHash> seen;
    std::vector<std::uint64_t> enc;
    const bool parallel = request.limits.threads > 1;
    while (!layer.empty()) {
      if (term.expired()) {
        result.status = PlanStatus::Timeout;
        result.message = "time limit reached before the beam reached a goal";  // unless one was found
        break;
      }
      // The children of every state of the layer, on every thread. A child's f is pruned here
      // against the best goal of the layers before only; the pass below prunes it against the
      // goals met before it in the serial order, so that the beam is the same on every thread
      // count.
      generated.resize(layer.size());
      const double bestBefore = best;
      const auto expandRange = [&](std::size_t begin, std::size_t end) {
        DecisionState scratch;
        for (std::size_t i = begin; i < end; ++i) {
          const Node& from = layer[i];
          std::vector<Child>& out = generated[i];
          out.clear();
          successors.expand(from.state, scratch, [&](int action, const DecisionState& c) {
            if (c.done()) {
              out.push_back({{}, c.makespan, action, true});
              return;
            }
            const double f = std::max(from.f, heuristic.estimate(c));
            out.push_back({f < bestBefore ? c : DecisionState{}, f, action, false});
          });
        }
      };
      if (parallel)
        parallelRanges(layer.size(), 1, expandRange);
      else
        expandRange(0, layer.size());
      children.clear();
      seen.clear();
      for (int i = 0; i < static_cast<int>(layer.size()); ++i)
        for (Child& c : generated[static_cast<std::size_t>(i)]) {
          ++stats.generated;
          if (c.goal) {
            if (c.f < best) {
              best = c.f;
              bestActions = actionsTo(history, i, c.action);
            }
            continue;
          }
          if (c.f >= best) continue;
          enc.clear();
          codec.encode(c.state, enc);
          if (!seen.insert(enc).second) continue;
          children.push_back({std::move(c.state), c.f, i, c.action});
        }
      if (children.size() > width) {
        // The cheap estimate picks a few times the width, the refined f the width among them.
        const std::size_t shortlist = std::min(children.size(), heuristic.refine ? 4 * width : width);
        byF(children);
        children.resize(shortlist);
        if (heuristic.refine) {
          const auto refineRange = [&](std::size_t begin, std::size_t end) {
            for (std::size_t j = begin; j < end; ++j)
              children[j].f = heuristic.refine(children[j].state, children[j].f);
          };
          if (parallel)
            parallelRanges(children.size(), 8, refineRange);
          else
            refineRange(0, children.size());
        }
        byF(children);
        children.resize(width);
      }
      std::erase_if(children, [&](const Node& c) { return c.f >= best; });
      ++stats.layers;
      stats.kept += children.size();
      history.emplace_back();
      for (const Node& c : children) history.back().emplace_back(c.parent, c.action);
      layer.swap(children);
    }
    result.stats = statsJson(stats);
    if (bestActions.empty()) {
      if (result.status != PlanStatus::Timeout) {
        result.status = PlanStatus::Infeasible;
        result.message = "no complete plan in the decision graph";
      }
      return result;
    }
    DecisionState s = model.initialState(request.robots);
    result.trips = successors.replay(s, bestActions, "beam");
    result.makespan = s.makespan;
    // Cut by its limit, it returns the best goal it reached, with status timeout (Planner.hpp).
    if (result.status == PlanStatus::Timeout)
      result.message = "time limit reached; returning the best goal the beam reached";
    else
      result.status = PlanStatus::Solved;
    return result;
  }

 private:
  // Least f first (ties in the order they were generated: deterministic).
  static void byF(std::vector<Node>& nodes) {
    std::stable_sort(nodes.begin(), nodes.end(), [](const Node& a, const Node& b) { return a.f < b.f; });
  }

  // The decisions from the root to the child `action` of state `at` of the last layer.
  static std::vector<int> actionsTo(const std::vector<std::vector<std::pair<int, int>>>& history, int at, int action) {
    std::vector<int> actions{action};
    for (std::size_t l = history.size(); l-- > 0;) {
      const auto [parent, a] = history[l][static_cast<std::size_t>(at)];
      actions.push_back(a);
      at = parent;
    }
    std::reverse(actions.begin(), actions.end());
    return actions;
  }
};

const RegisterPlanner beamRegistration{{
    "beam",
    "beam search over decision epochs ranked by A*'s admissible f; astar's default seed",
    {.exact = false, .threads = true, .seeded = false, .max_exits = 0, .max_objects = ObjectSet::kInlineBits},
    BeamOptions::schema(),
    [] { return std::make_unique<BeamPlanner>(); },
}};

}  // namespace
}  // namespace mrcr
