// lns: an anytime large-neighbourhood search for large rooms (beyond the paper, whose planners
// stop at greedy and MCTS for n = 200). It starts from a complete plan (another planner's, or a
// plan file), keeps it as one visit sequence per robot (LnsSchedule.hpp) and repeatedly
// re-optimises a window of it: consecutive visits of one or two robots (LnsWindows.hpp), solved
// exactly by the engine's A* with the rest of the plan fixed (LnsWindowSolve.hpp says what is
// exact). A window's answer is spliced into the sequences and the whole plan re-timed through the
// TimingModel; the move is kept only if the re-timed plan is better in (makespan, then the sum of
// the robots' finish times), so the incumbent is always a complete plan that satisfies MODEL.md
// and never worse than the start. Several exits and static obstacles need nothing of their own:
// the timing model and the motion oracle handle them, and a window decides its trips' exits.
// Every set over all objects is an ObjectSet (no width limit); A* works on the window's few.
//
// Rounds: a batch of windows on pairwise disjoint robots is picked (seeded), solved concurrently
// with TBB (--threads), and the moves are applied in a fixed order: the batch's re-timed plans
// best first (ties: the order drawn), the first that improves the incumbent taken as it is and
// each further one re-timed on top of the moves taken so far and kept if that still improves.
// So the plan is a function of the instance, the options and --seed, whatever the thread count,
// as long as the clock ends no round (stats.stopped_by != "time" and no window cut by
// window_time: windows_cut == 0).
// Ends when the time limit or a stop request comes (status `timeout`, the incumbent returned),
// after `rounds` rounds, or when no untried window is left on the incumbent (status `solved`).
// When a window covering every robot from its first visit was searched to the end (k <= 2 and
// n <= window), the plan is exact for the model's decision epochs, as astar's, and lower_bound
// says so.
//
// Options (declared by LnsOptions::schema below; `mrcr planners lns` prints them):
//   start        planner whose plan starts the search (default greedy; any registered one but
//                lns). It runs under a child termination with start_share of the time left.
//   start_plan   an mrcr-plan/1 file to start from instead (its robots' object order and exits;
//                its times are re-timed here, never trusted). Default empty: use `start`.
//   start_share  share of the time left the start planner may use (default 0.25).
//   window       most objects in a window, 1..16 (default 8): A*'s branching grows with it.
//   windows      window kinds to draw, comma-separated: robot, pair, region (default all three).
//   batch        windows per round, 1..64 (default 4): a fixed number, so that the plan does not
//                depend on --threads; rounds with more windows than threads queue them.
//   rounds       most rounds, 0 for no limit (default 0).
//   window_time  seconds of A* per window (default 2); a window cut short keeps its best
//                sub-plan, and counts in windows_cut.
//   heuristic    A*'s admissible estimate (default bounds; heuristics/SearchHeuristic.hpp).
//   window_exits all (default): with several exits a window's A* branches over every trip's
//                return exit (exact over exits too); best: each trip returns where its drop ends
//                earliest, a search E times smaller (LnsWindowSolve.hpp).

#include <algorithm>
#include <numeric>
#include <optional>

#include "engine/model/InputError.hpp"
#include "engine/motion/ParallelRanges.hpp"
#include "engine/plan/PlanJson.hpp"
#include "engine/planner/Planner.hpp"
#include "engine/planner/PlannerStats.hpp"
#include "engine/planners/LnsSchedule.hpp"
#include "engine/planners/LnsWindowSolve.hpp"
#include "engine/planners/LnsWindows.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr {
namespace {

std::string lnsStartProblem(const std::string& name) {
  if (name == "lns") return "--option start: lns cannot start from itself";
  const auto& registry = plannerRegistry();
  if (std::none_of(registry.begin(), registry.end(), [&](const PlannerInfo& p) { return p.name == name; }))
    return "--option start: unknown planner '" + shownText(name, 60) + "' (known: " + knownPlanners() + ")";
  return "";
}

std::string lnsWindowsProblem(const std::string& names) {
  std::string problem;
  parseLnsWindowKinds(names, problem);
  return problem;
}

std::vector<std::string> lnsHeuristicNames() {
  std::vector<std::string> names;
  for (const auto& h : heuristicRegistry()) names.push_back(h.name);
  return names;
}

// The options, declared once (documented in this file's header) and read back typed.
struct LnsOptions {
  std::string start, start_plan, heuristic;
  double start_share = 0.25, window_time = 2;
  int window = 8, batch = 4;
  long long rounds = 0;
  bool all_exits = true;
  std::vector<LnsWindowKind> kinds;

  static OptionSchema schema() {
    return {
        OptionSpec::text("start", "greedy", "planner whose plan starts the search (any but lns)", lnsStartProblem),
        OptionSpec::text("start_plan", "", "mrcr-plan/1 file to start from instead of `start` (re-timed)"),
        OptionSpec::number("start_share", 0.25, 0, 1, "share of the time left the start planner may use"),
        OptionSpec::integer("window", 8, 1, 16, "most objects in a window (A* solves each exactly)"),
        OptionSpec::text("windows", "robot,pair,region", "window kinds drawn: robot, pair, region (comma-separated)",
                         lnsWindowsProblem),
        OptionSpec::integer("batch", 4, 1, 64, "windows per round, on disjoint robots, solved concurrently"),
        OptionSpec::integer("rounds", 0, 0, "most rounds; 0: until converged or the time limit"),
        OptionSpec::number("window_time", 2.0, 1e-3, 3600, "seconds of A* per window"),
        OptionSpec::oneOf("heuristic", "bounds", lnsHeuristicNames(), "A*'s admissible estimate for windows"),
        OptionSpec::oneOf("window_exits", "all", {"all", "best"},
                          "several exits: a window branches over every return exit, or takes the earliest drop"),
    };
  }
  explicit LnsOptions(const PlannerOptions& o)
      : start(o.text("start")),
        start_plan(o.text("start_plan")),
        heuristic(o.text("heuristic")),
        start_share(o.number("start_share")),
        window_time(o.number("window_time")),
        window(static_cast<int>(o.integer("window"))),
        batch(static_cast<int>(o.integer("batch"))),
        rounds(o.integer("rounds")),
        all_exits(o.text("window_exits") == "all") {
    std::string problem;
    kinds = parseLnsWindowKinds(o.text("windows"), problem);
  }
};

struct LnsStats {
  std::string start;  // the start planner, or "file"
  double start_makespan = 0;
  std::optional<double> start_retimed_makespan;  // its sequences re-timed here, when they differ
  std::string stopped_by;                        // time | rounds | converged
  std::uint64_t rounds = 0, windows = 0;
  std::uint64_t windows_improved = 0;   // the sub-plan beat the window's current end
  std::uint64_t windows_exhausted = 0;  // A* ended by itself
  std::uint64_t windows_cut = 0;        // A* stopped by window_time (or the planner's clock)
  std::uint64_t retime_failures = 0;    // sequences that re-timing refused
  std::uint64_t moves = 0;              // moves kept
  nlohmann::json moves_by_kind = nlohmann::json::object();
  std::uint64_t expanded = 0;                      // A* expansions over all windows
  std::vector<std::pair<double, double>> history;  // (planner seconds, makespan) at each gain
  bool exact = false;                              // a whole-instance window was exhausted
  nlohmann::json options;
  template <class F>
  void fields(F&& f) const {
    f("start", start);
    f("start_makespan", start_makespan);
    f("start_retimed_makespan", start_retimed_makespan);
    f("stopped_by", stopped_by);
    f("rounds", rounds);
    f("windows", windows);
    f("windows_improved", windows_improved);
    f("windows_exhausted", windows_exhausted);
    f("windows_cut", windows_cut);
    f("retime_failures", retime_failures);
    f("moves", moves);
    f("moves_by_kind", moves_by_kind);
    f("expanded", expanded);
    f("history", history);
    f("exact", exact);
    f("options", options);
  }
};

// One window's outcome: the A* answer and, if it found a sub-plan, the re-timed whole plan.
struct LnsCandidate {
  LnsWindowResult window;
  std::optional<LnsSchedule> schedule;
};

class LnsPlanner final : public Planner {
 public:
  SolveResult solve(const Problem& problem, const SolveRequest& request, const PlannerOptions& options,
                    const Termination& term) override {
    const LnsOptions opt(options);
    const Instance& in = problem.instance;
    const TimingModel model(problem.motion, request.lookahead);
    LnsStats stats;
    stats.options = options.values();

    // The start: a planner's plan (kept as it is if re-timing does worse) or a file's order.
    SolveResult result;
    LnsSequences startSequences;
    if (!opt.start_plan.empty()) {
      const std::string source = "--option start_plan: " + opt.start_plan;
      const Plan plan = loadPlan(opt.start_plan);
      if (plan.robots != request.robots)
        throw InputError(source + ": robots: the plan is for " + std::to_string(plan.robots) + ", the solve for " +
                         std::to_string(request.robots));
      startSequences = sequencesOfTrips(in, request.robots, plan.trips, source);
      stats.start = "file";
    } else {
      SolveRequest startRequest = request;
      startRequest.options = nlohmann::json::object();
      startRequest.limits.time_s = std::max(1e-3, term.remaining() * opt.start_share);
      const Termination startTerm = term.child(startRequest.limits.time_s);
      result = runPlanner(opt.start, problem, startRequest, startTerm);
      stats.start = opt.start;
      if (result.trips.empty()) return result;  // infeasible, out of memory, or no time for a plan
      startSequences = sequencesOfTrips(in, request.robots, result.trips, "lns: start plan of " + opt.start);
      stats.start_makespan = result.makespan;
    }
    std::optional<LnsSchedule> current = retime(model, startSequences);
    if (!current) {
      if (!opt.start_plan.empty())
        throw InputError("--option start_plan: " + opt.start_plan +
                         ": its order cannot be re-timed (an object is not reachable when its turn comes)");
      stats.stopped_by = "start plan not re-timable";
      result.stats = statsJson(stats);
      return result;  // the start planner's plan, as it is
    }
    if (opt.start_plan.empty()) {
      if (current->makespan != result.makespan) stats.start_retimed_makespan = current->makespan;
    } else {
      stats.start_makespan = current->makespan;
    }
    // The start planner's own plan stays the answer until the search beats it.
    const bool haveStartTrips = !result.trips.empty();
    const double startMakespan = haveStartTrips ? result.makespan : current->makespan;
    stats.history.emplace_back(term.elapsed(), std::min(startMakespan, current->makespan));

    const LnsWindowSolver solver(problem.motion, request.lookahead, opt.heuristic, opt.all_exits);
    LnsWindowPicker picker(in, opt.window, opt.kinds, request.seed);
    double provenBound = 0;
    for (;;) {
      if (term.expired()) {
        stats.stopped_by = "time";
        break;
      }
      if (opt.rounds > 0 && stats.rounds >= static_cast<std::uint64_t>(opt.rounds)) {
        stats.stopped_by = "rounds";
        break;
      }
      const std::vector<LnsWindow> windows = picker.pick(*current, opt.batch);
      if (windows.empty()) {
        stats.stopped_by = "converged";
        break;
      }
      ++stats.rounds;
      std::vector<LnsCandidate> candidates(windows.size());
      parallelRanges(windows.size(), 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i != end; ++i) {
          const Termination windowTerm = term.child(opt.window_time);
          candidates[i].window = solver.solve(*current, windows[i], windowTerm);
          if (candidates[i].window.sequences) candidates[i].schedule = retime(model, *candidates[i].window.sequences);
        }
      });
      for (const LnsCandidate& c : candidates) {
        ++stats.windows;
        stats.expanded += c.window.expanded;
        stats.windows_exhausted += c.window.exhausted;
        stats.windows_cut += !c.window.exhausted;
        stats.windows_improved += c.window.sequences.has_value();
        stats.retime_failures += c.window.sequences && !c.schedule;
        if (c.window.whole && c.window.exhausted)
          provenBound = c.window.sequences ? c.window.bestEnd : c.window.windowEnd * (1 - 1e-9);
      }
      if (applyMoves(model, windows, candidates, *current, stats, term)) {
        picker.planChanged();
        stats.history.emplace_back(term.elapsed(), std::min(startMakespan, current->makespan));
      }
      if (provenBound > 0) {  // the whole instance was searched: no window can do better
        stats.stopped_by = "converged";
        break;
      }
    }

    const bool searchBetter = !haveStartTrips || current->makespan < result.makespan;
    if (searchBetter) {
      result.trips = current->materialize(model);
      result.makespan = current->makespan;
    }
    result.status = stats.stopped_by == "time" ? PlanStatus::Timeout : PlanStatus::Solved;
    result.message = result.status == PlanStatus::Timeout ? "time limit reached; returning the best plan so far" : "";
    // A whole-instance window searched to its end bounds every plan of the decision epochs.
    if (provenBound > 0) {
      stats.exact = true;
      result.lower_bound = std::min(result.makespan, provenBound);
    }
    result.stats = statsJson(stats);
    return result;
  }

 private:
  // Applies the batch's improving moves in a fixed order (see the file's header); true if any.
  static bool applyMoves(const TimingModel& model, const std::vector<LnsWindow>& windows,
                         const std::vector<LnsCandidate>& candidates, LnsSchedule& current, LnsStats& stats,
                         const Termination& term) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (candidates[i].schedule && improves(*candidates[i].schedule, current)) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return improves(*candidates[a].schedule, *candidates[b].schedule);
    });
    bool any = false;
    for (std::size_t i : order) {
      std::optional<LnsSchedule> next;
      if (!any) {
        next = candidates[i].schedule;
      } else {
        if (term.expired()) break;
        LnsSequences seqs = current.sequences();
        const LnsSequences theirs = candidates[i].schedule->sequences();
        for (const LnsSegment& s : windows[i].segments) seqs[s.robot] = theirs[s.robot];
        next = retime(model, seqs);
        if (!next || !improves(*next, current)) continue;
      }
      current = std::move(*next);
      any = true;
      ++stats.moves;
      const char* kind = toString(windows[i].kind);
      stats.moves_by_kind[kind] = stats.moves_by_kind.value(kind, 0) + 1;
    }
    return any;
  }
};

const RegisterPlanner lnsRegistration{{
    "lns",
    "large-neighbourhood search: windows of one or two robots re-planned exactly by A*, the rest fixed (anytime)",
    {.exact = false, .threads = true, .seeded = true, .max_exits = 0},
    LnsOptions::schema(),
    [] { return std::make_unique<LnsPlanner>(); },
}};

}  // namespace
}  // namespace mrcr
