// mcts: the paper's Monte Carlo tree search (Sec. IV-D). The tree
// (MctsTree) runs over decision states with UCB selection on normalised rollout makespans,
// expands all children of a leaf at once and estimates each by an interaction-free greedy
// rollout. A decision ends, and the root's most visited child becomes the next trip, when
//   the tree holds nodes min(levels, m) decisions below the root (m = objects unassigned; the
//   root's own expansion makes level 1) and at least `iterations` iterations ran for this decision,
// or earlier when the root has a single action, the tree is exhausted, the decision's time
// share is spent, or the memory budget would be exceeded. Committed trips are the tree's edges,
// which TimingModel timed exactly from the committed state: the plan is valid as written.
//
// Anytime: each decision may use 2 / (m + 1) of the remaining time, m being the objects
// still unassigned (decision i weighs m_i, the branching it faces, out of the m(m+1)/2 all
// remaining decisions weigh together). When the time limit is reached, the remaining decisions
// are made by the greedy rule (engine/planners/GreedyRule.hpp), which costs milliseconds, so a
// feasible instance always gets a complete plan and status `solved`; stats say how many
// decisions the clock cut short (`time_limited_decisions`) or the greedy rule made
// (`greedy_decisions`). Status `infeasible` only when the timing model meets a dead end.
//
// Several exits (MODEL.md "A trip"): an action is still an object for the robot released first;
// the timing model times its trip from the exit that robot is at and returns it to the exit where
// its drop ends earliest (TimingModel::plan, kBestExit), and the rollout follows each robot's exit
// (InteractionFreeRollout.hpp).
//
// Incumbent: the greedy plan (GreedyRule from the initial state: the greedy planner's plan,
// milliseconds) is kept as an incumbent and returned when the committed tree plan turns out longer, which happens
// because rollouts ignore robot interactions (the exit queue above all) and so may mislead the
// tree. Stats report both makespans and which one was returned (`returned`: "mcts" | "greedy"),
// so a study of the tree alone can read `mcts_makespan`; option incumbent=false disables it.
//
// Reproducible: the tree is a function of the instance, the request and `seed` (ties are broken
// by a seeded splitmix64; rollouts run in parallel but fill fixed slots), so the same seed gives
// the same plan for any thread count, as long as the clock ends no decision
// (time_limited_decisions == 0).
//
// Options (declared by MctsOptions::schema below; `mrcr planners mcts` prints them):
//   iterations   integer >= 0, default 32: least iterations (select/expand/rollout rounds) per
//                decision; 0 leaves only the paper's depth rule.
//   exploration  number >= 0, default 1: the constant c of UCB = q + c sqrt(ln N / n), q in [0,1]
//                (1 = the paper's formula on normalised makespans).
//   levels       integer >= 1, default 3: the paper's "after we expanded three levels".
//   incumbent    boolean, default true: return the greedy plan when it is shorter (see above).
#include <cmath>
#include <limits>
#include <optional>

#include "engine/planner/Planner.hpp"
#include "engine/planner/PlannerStats.hpp"
#include "engine/planners/GreedyRule.hpp"
#include "engine/planners/MctsTree.hpp"
#include "engine/timing/TimingModel.hpp"

namespace mrcr {
namespace {

// The options, declared once (documented in this file's header) and read back typed.
struct MctsOptions {
  int iterations = 32;
  double exploration = 1.0;
  int levels = 3;
  bool incumbent = true;

  static OptionSchema schema() {
    return {
        OptionSpec::integer("iterations", 32, 0, 1'000'000'000, "least select/expand/rollout rounds per decision"),
        OptionSpec::number("exploration", 1.0, 0, std::numeric_limits<double>::infinity(),
                           "UCB constant c of UCB = q + c sqrt(ln N / n)"),
        OptionSpec::integer("levels", 3, 1, 1'000'000'000, "tree levels below the root before a commit"),
        OptionSpec::flag("incumbent", true, "return the greedy plan when it is shorter"),
    };
  }
  explicit MctsOptions(const PlannerOptions& o)
      : iterations(static_cast<int>(o.integer("iterations"))),
        exploration(o.number("exploration")),
        levels(static_cast<int>(o.integer("levels"))),
        incumbent(o.flag("incumbent")) {}
};

struct MctsStats {
  double mcts_makespan = 0;               // the committed tree plan, greedy completion included
  std::string returned = "mcts";          // "mcts" | "greedy": the plan returned
  std::optional<double> greedy_makespan;  // the incumbent's, when it is on and complete
  std::uint64_t iterations = 0, rollouts = 0, nodes = 0, peak_nodes = 0, commits = 0;
  std::uint64_t greedy_decisions = 0;        // decisions made by the greedy rule after the tree
  std::uint64_t time_limited_decisions = 0;  // decisions the clock cut short
  std::optional<bool> memory_limited;        // true when the budget cut a decision's tree
  nlohmann::json options;
  template <class F>
  void fields(F&& f) const {
    f("mcts_makespan", mcts_makespan);
    f("returned", returned);
    f("greedy_makespan", greedy_makespan);
    f("iterations", iterations);
    f("rollouts", rollouts);
    f("nodes", nodes);
    f("peak_nodes", peak_nodes);
    f("commits", commits);
    f("greedy_decisions", greedy_decisions);
    f("time_limited_decisions", time_limited_decisions);
    f("memory_limited", memory_limited);
    f("options", options);
  }
};

class MctsPlanner final : public Planner {
 public:
  SolveResult solve(const Problem& problem, const SolveRequest& request, const PlannerOptions& options,
                    const Termination& term) override {
    const MctsOptions opt(options);
    const TimingModel model(problem.motion, request.lookahead);
    const InteractionFreeRollout rollout(problem.motion);
    MctsTree tree(model, rollout, model.initialState(request.robots), opt.exploration, request.seed);

    SolveResult result;
    std::uint64_t commits = 0, timeLimited = 0, peakNodes = 0;
    bool memoryLimited = false;
    while (!tree.rootState().done() && !term.expired()) {
      const int m = tree.rootState().unassigned.count();
      const double share = term.remaining() * 2.0 / (m + 1);
      const double start = term.elapsed();
      for (int it = 0; !tree.exhausted(); ++it) {
        if (tree.rootExpanded() && tree.rootActions() <= 1) break;
        if (it >= opt.iterations && tree.depth() >= std::min(opt.levels, m)) break;
        if (term.expired() || (it > 0 && term.elapsed() - start >= share)) {
          ++timeLimited;
          break;
        }
        if (!term.memoryAllows(tree.bytesAfterExpansion())) {
          memoryLimited = true;
          break;
        }
        tree.iterate(&term);
        peakNodes = std::max<std::uint64_t>(peakNodes, tree.liveNodes());
      }
      if (!tree.rootExpanded()) break;  // no time or memory for even one look: go greedy
      const auto trip = tree.commit();
      if (!trip) return deadEnd(result);
      result.trips.push_back(model.materialize(*trip));
      ++commits;
    }

    // The clock, not the search, decided the rest of the plan: say so (the greedy completion
    // below is the best plan so far). A memory-limited tree still plans every decision.
    if (!tree.rootState().done() && term.expired()) result.status = PlanStatus::Timeout;
    DecisionState state = tree.rootState();
    GreedyRule rule(model);
    MctsStats stats;
    for (; !state.done(); ++stats.greedy_decisions)
      if (!rule.decide(state, result.trips)) return deadEnd(result);

    result.makespan = state.makespan;
    stats.mcts_makespan = state.makespan;
    if (opt.incumbent) {
      DecisionState g = model.initialState(request.robots);
      std::vector<Trip> greedyTrips;
      if (completeGreedily(model, g, greedyTrips)) {
        stats.greedy_makespan = g.makespan;
        if (g.makespan < result.makespan) {
          result.trips = std::move(greedyTrips);
          result.makespan = g.makespan;
          stats.returned = "greedy";
        }
      }
    }
    stats.iterations = tree.iterations();
    stats.rollouts = tree.rollouts();
    stats.nodes = tree.nodesCreated();
    stats.peak_nodes = peakNodes;
    stats.commits = commits;
    stats.time_limited_decisions = timeLimited;
    if (memoryLimited) stats.memory_limited = true;
    stats.options = options.values();
    result.stats = statsJson(stats);
    return result;
  }

 private:
  static SolveResult deadEnd(SolveResult& result) {
    result.status = PlanStatus::Infeasible;
    result.trips.clear();
    result.message = "no unassigned object can be reached";
    return result;
  }
};

const RegisterPlanner mctsRegistration{{
    "mcts",
    "paper Sec. IV-D: UCB tree search over decision states with greedy interaction-free rollouts",
    {.exact = false, .threads = true, .seeded = true, .max_exits = 0},
    MctsOptions::schema(),
    [] { return std::make_unique<MctsPlanner>(); },
}};

}  // namespace

}  // namespace mrcr
