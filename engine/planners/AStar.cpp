// astar: the paper's near-optimal A* (Sec. IV-A) over the model's
// decision epochs (parallel/DecisionSuccessors.hpp: the robot released first takes any
// object the timing model can plan), run by parallel/HdaStar. It is exact for those epochs: when
// it ends with status `solved`, no plan in that graph has a smaller makespan, and every plan
// greedy, crp-dp and mcts build lies in it. With several exits a decision is an object and the
// exit its trip returns to, and the state holds the exit each robot is at (StateCodec.hpp), so
// the search stays exact over those epochs.
//
// Threads: one planner name for serial and parallel search. `--threads N` (Limits::threads)
// runs hash-distributed A* with N workers; N = 1 is plain A* in the calling thread. The makespan
// is the same for every N (the stopping rule keeps optimality); the plan may differ on ties.
//
// Anytime: the search starts with an incumbent, the best plan of the `incumbent` planners, and
// prunes every state with f >= incumbent; a goal found with a smaller makespan replaces it. When
// the time limit is reached the incumbent is returned with status `timeout` and `lower_bound` =
// the least f left unexplored. When the memory budget (--memory-limit: state tables, open lists
// and message buffers, counted in bytes) would be exceeded the search stops the same way: the
// status `out_of_memory`, stats.stopped_by = "memory" and the incumbent's makespan in
// stats.best_makespan (its trips are dropped: an out_of_memory plan's trips are never checked).
//
// Options (`--option KEY=VALUE`; declared by AStarOptions::schema below, `mrcr planners astar`):
//   heuristic  bounds (default) | machines | paper | blind: heuristics/SearchHeuristic.hpp.
//              `machines` is TripTimeBounds::remaining (parallel-machine bounds over the
//              remaining objects' minimal trip times given the robots' release times, the exit's
//              capacity and the robots' last drops); `bounds` adds the exact two-robot partition
//              of those trips when a state is expanded; `paper` is the paper's H(s). All are
//              admissible; bounds >= machines >= paper.
//   incumbent  comma-separated planner names whose best plan seeds the search (default
//              greedy,beam; for example greedy,beam,dp-pareto, greedy,crp-dp or mcts), or none.
//              Each may use a fifth of the time left when it starts (anytime planners such as
//              mcts would otherwise take it all). beam (engine/planners/Beam.cpp) ranks by this
//              search's own f and finds the optimum, or a plan within 0.02 % of it, in 0.05-2 s
//              on rooms of 22-30 objects: A* then stores little more than the states it expands
//              (scattered-n25-s1, with refine=auto below: 6.35 M states and 0.6 GB, against 27 M
//              and 2.9 GB with dp's plan as the incumbent and lazy refinement).
//              With --threads > 1 the first seed and those that use every thread (beam, dp:
//              `mrcr planners`) run before the search, on all threads; the others run beside it,
//              on one thread (a plan of theirs lowers the incumbent as soon as it is found), so
//              that no core waits for them.
//              A seed that refuses the room (dp with several exits or beyond its object limit)
//              or runs out of memory or time gives no plan and costs (nearly) nothing. Any seed's
//              plan is a valid plan of the same timing model, so pruning f >= its makespan keeps
//              the search exact.
//   fallback   comma-separated planner names run only when the search is cut by its time limit
//              (default dp), with the fifth of the time left at the search's start that the
//              search then leaves them; their best plan is returned if it beats the search's. So a
//              timed-out search returns a plan no worse than the subset DP's (Sec. IV-B) whenever
//              the DP finishes in that time, and a search that proves the optimum never waits for
//              the DP (3.5 s of scattered-n25-s1's 25 s on one thread; 11-19 s on cluttered rooms
//              of 22-24 objects). none: no fallback, the search takes all the time.
//   batch      integer >= 1, default 128: states per message between HDA* workers (32 and a flush
//              every 16 steps sent batches of 16 states and took 7 % more time on two threads).
//   warmup     integer >= 0, default 2000: with --threads > 1, states expanded serially before
//              the worker threads start, for at most 10 ms (SearchSettings::warmupSeconds): an
//              easy instance ends before; 0 starts them at once.
//   refine     auto (default) | eager | lazy: when the heuristic's refined bound (`bounds`: the
//              partition) is computed: lazily when a state first reaches the top of its open
//              list, or eagerly when it is stored (HdaStar.hpp, SearchSettings::eagerRefineGap
//              says when each pays); auto is eager while the incumbent is within 0.2 % of the
//              root's bound.
//   probe      integer >= 0, default 5000: when seeds after the first run before the search,
//              first a search of at most this many expansions (shared by the threads) with the
//              first seed's incumbent. If it proves the optimum, the other seeds are skipped
//              (stats.probe says which): on some cluttered rooms of 20-24 objects the search
//              proves the optimum in 200-1,400 states, while beam's seed takes 0.7-0.9 s there
//              (on one thread). If not, the probe is dropped (its best goal, if any, kept as an
//              incumbent), the seeds run, and the search starts again: 0.06-0.1 s lost on
//              scattered-n23-s2 (the motion-cost cache it filled stays filled).
//              0: none.
//
// Stats: `gap` = (makespan - lower_bound) / makespan of the returned plan (0 when solved), so
// that an anytime answer says how far from proven it is; `seeded_s`, the seconds before the
// search (its seeds and the probe), and `search_s`, the search's.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "engine/model/InputError.hpp"
#include "engine/planner/Planner.hpp"
#include "engine/planner/PlannerStats.hpp"
#include "engine/planners/AStarSeeds.hpp"
#include "engine/planners/AStarStats.hpp"
#include "heuristics/LowerBounds.hpp"
#include "heuristics/SearchHeuristic.hpp"
#include "instances/io/JsonFile.hpp"
#include "parallel/BesideThread.hpp"
#include "parallel/DecisionSuccessors.hpp"
#include "parallel/HdaStar.hpp"
#include "parallel/StateCodec.hpp"

namespace mrcr {
namespace {

using astar_seeds::kTimeShare;
using astar_stats::AStarStats;
using astar_stats::endName;
namespace seeding = astar_seeds;

// refine=auto: eager refinement while the incumbent is within 0.2 % of the root's bound (beam's
// plan usually is; greedy's, 1.5-4 % above the optimum, and dp's, 0.3-1 %, are not).
// SearchSettings::eagerRefineGap. The root's bound is within 1e-6 of the optimum on most rooms,
// but not all: on cluttered-n24-s2 it is 0.14 % below, and with beam's optimal plan the search
// took 2.84 s lazily, 2.51 s eagerly (cluttered-n25-s1, beam 0.012 % above: 3.18 s, 2.98 s).
constexpr double kEagerRefineGap = 2e-3;

std::vector<std::string> heuristicNames() {
  std::vector<std::string> names;
  for (const auto& h : heuristicRegistry()) names.push_back(h.name);
  return names;
}

// The options, declared once (documented in this file's header) and read back typed.
struct AStarOptions {
  std::string heuristic;
  std::vector<std::string> incumbent;
  std::vector<std::string> fallback;  // those not among `incumbent`
  int batch = 128;
  long long warmup = 2000;
  long long probe = 5000;
  std::string refine;

  static OptionSchema schema() {
    return {
        OptionSpec::oneOf("heuristic", "bounds", heuristicNames(),
                          "admissible estimate (heuristics/SearchHeuristic.hpp)"),
        OptionSpec::text("incumbent", "greedy,beam",
                         "comma-separated planners whose best plan seeds the search, or none",
                         [](const std::string& v) { return seeding::listProblem("incumbent", v); }),
        OptionSpec::text("fallback", "dp", "planners run only after a search its time limit cut, or none",
                         [](const std::string& v) { return seeding::listProblem("fallback", v); }),
        OptionSpec::integer("batch", 128, 1, 1'000'000, "states per message between HDA* workers"),
        OptionSpec::integer("warmup", 2000, 0, "states expanded serially before --threads > 1 workers start"),
        OptionSpec::integer("probe", 5000, 0, "expansions tried before seeds after the first"),
        OptionSpec::oneOf("refine", "auto", {"auto", "eager", "lazy"},
                          "when the heuristic's refined bound is computed"),
    };
  }
  explicit AStarOptions(const PlannerOptions& o)
      : heuristic(o.text("heuristic")),
        batch(static_cast<int>(o.integer("batch"))),
        warmup(o.integer("warmup")),
        probe(o.integer("probe")),
        refine(o.text("refine")) {
    std::stringstream names(o.text("incumbent"));
    for (std::string name; std::getline(names, name, ',');)
      if (name != "none" && !name.empty()) incumbent.push_back(name);
    std::stringstream late(o.text("fallback"));
    for (std::string name; std::getline(late, name, ',');)
      if (name != "none" && !name.empty() && std::find(incumbent.begin(), incumbent.end(), name) == incumbent.end())
        fallback.push_back(name);
  }
};

class AStarPlanner final : public Planner {
 public:
  SolveResult solve(const Problem& problem, const SolveRequest& request, const PlannerOptions& options,
                    const Termination& term) override {
    const auto started = std::chrono::steady_clock::now();
    const AStarOptions opt(options);
    const TripTimeBounds bounds(problem.motion);
    const SearchHeuristic heuristic = makeHeuristic(opt.heuristic, bounds);
    const TimingModel model(problem.motion, request.lookahead);
    const DecisionSuccessors successors(model);
    const StateCodec codec(request.robots, problem.instance.size(), problem.instance.robot.drop_time,
                           problem.instance.exitCount());
    const DecisionState root = model.initialState(request.robots);

    SolveResult result;
    if (root.done()) return result;

    // The incumbent: the best plan of the seeding planners. With one thread they run one after
    // another before the search. With more, the first and those that use every thread (beam, dp:
    // PlannerCapabilities::threads) run before it, on all threads; the others run on a thread of
    // their own beside the search (one thread each, one after another), and each plan that beats
    // the incumbent reaches the workers through `shared` (SearchSettings::sharedIncumbent). A
    // one-thread seed before the search would leave every thread but one idle for its whole run
    // (a seed may take a fifth of the time left), and beam, when it ran beside the search, took a
    // core from the workers (0.9 s of cluttered-n26-s3's 8.3 s) while they searched with greedy's
    // incumbent, 3 % above the optimum, and stored the states beam's plan prunes.
    SolveResult incumbent;
    incumbent.status = PlanStatus::Infeasible;
    std::string source = "none";
    nlohmann::json seeds = nlohmann::json::object();
    std::vector<std::string> first, besides;
    for (const auto& name : opt.incumbent)
      (first.empty() || request.limits.threads == 1 || seeding::usesThreads(name) ? first : besides).push_back(name);
    const bool beside = !besides.empty();
    SearchSettings settings;
    settings.threads = request.limits.threads;
    settings.batchStates = static_cast<std::size_t>(opt.batch);
    settings.warmupExpansions = static_cast<std::uint64_t>(opt.warmup);
    settings.eagerRefineGap = opt.refine == "lazy"    ? 0.0
                              : opt.refine == "eager" ? std::numeric_limits<double>::infinity()
                                                      : kEagerRefineGap;
    std::optional<SearchOutcome> proved;  // the probe's search, when it proved the optimum
    nlohmann::json probeStats;
    for (std::size_t i = 0; i < first.size(); ++i) {
      if (i == 1 && opt.probe > 0) {
        // The probe (option `probe`): the search with the first seed's incumbent, on a budget.
        SearchSettings probe = settings;
        // SearchSettings::expansionBudget is per worker: the threads share the probe's.
        const auto workers = static_cast<std::uint64_t>(std::max(1, settings.threads));
        probe.expansionBudget = (static_cast<std::uint64_t>(opt.probe) + workers - 1) / workers;
        if (!incumbent.trips.empty()) probe.incumbent = incumbent.makespan;
        SearchOutcome tried = hdaStar(successors, codec, heuristic, root, probe, term);
        probeStats = {{"expanded", tried.expanded},
                      {"proved", tried.end == SearchOutcome::End::Exhausted},
                      {"seconds", tried.seconds}};
        if (tried.end == SearchOutcome::End::Exhausted) {
          std::vector<std::string> skipped(first.begin() + 1, first.end());
          skipped.insert(skipped.end(), besides.begin(), besides.end());
          probeStats["skipped_seeds"] = skipped;
          proved = std::move(tried);
          break;
        }
        if (!tried.actions.empty() && (incumbent.trips.empty() || tried.best < incumbent.makespan)) {
          incumbent.trips = replayActions(successors, root, tried.actions, tried.best);
          incumbent.makespan = tried.best;
          source = "search";
        }
      }
      SolveResult r = seeding::run(first[i], problem, request, term, request.limits.threads);
      seeding::take(first[i], std::move(r), incumbent, source, seeds);
    }
    std::atomic<double> shared{incumbent.trips.empty() ? std::numeric_limits<double>::infinity() : incumbent.makespan};
    const Termination seedsTerm = term.child(term.remaining());  // stopped once the search ends
    std::vector<SolveResult> late(besides.size());
    std::exception_ptr lateError;
    std::function<void()> lateTask;
    if (beside && !proved)
      lateTask = [&] {
        try {
          for (std::size_t i = 0; i < besides.size(); ++i) {
            late[i] = seeding::run(besides[i], problem, request, seedsTerm, 1);
            if (!late[i].trips.empty() && late[i].makespan < shared.load()) shared.store(late[i].makespan);
          }
        } catch (...) {
          lateError = std::current_exception();
        }
      };
    BesideThread lateSeeds(seedsTerm, std::move(lateTask));

    if (!incumbent.trips.empty()) settings.incumbent = incumbent.makespan;
    settings.sharedIncumbent = beside ? &shared : nullptr;
    // A fifth of the time left is kept for the fallbacks, which run only if the search is cut.
    const Termination searchTerm = term.child(term.remaining() * (opt.fallback.empty() ? 1.0 : 1 - kTimeShare));
    const double seededAfter = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const SearchOutcome out =
        proved ? std::move(*proved) : hdaStar(successors, codec, heuristic, root, settings, searchTerm);
    if (beside) {
      lateSeeds.stopAndJoin();  // the search has proved or stopped: a seed still running is moot
      if (lateError) std::rethrow_exception(lateError);
      for (std::size_t i = 0; i < besides.size(); ++i)
        if (!proved) seeding::take(besides[i], std::move(late[i]), incumbent, source, seeds);
    }
    nlohmann::json fallbackStats;
    if (!opt.fallback.empty()) {
      if (out.end == SearchOutcome::End::Timeout) {
        for (const auto& name : opt.fallback)
          seeding::take(name, seeding::run(name, problem, request, term, request.limits.threads, 1.0), incumbent,
                        source, seeds);
        fallbackStats = {{"ran", opt.fallback}};
      } else {
        fallbackStats = {{"skipped", opt.fallback}};
      }
    }

    // A goal of the search beats the incumbent it knew when it found it, not necessarily a plan
    // a seed beside it found later.
    const bool improved = !out.actions.empty() && (incumbent.trips.empty() || out.best < incumbent.makespan);
    if (improved) {
      result.trips = replayActions(successors, root, out.actions, out.best);
      result.makespan = out.best;
      source = "search";
    } else if (!incumbent.trips.empty()) {
      result.trips = std::move(incumbent.trips);
      result.makespan = incumbent.makespan;
    }
    const bool havePlan = !result.trips.empty();
    std::optional<double> bestMakespan;  // out_of_memory: the plan not returned

    switch (out.end) {
      case SearchOutcome::End::Exhausted:
        if (havePlan) {
          result.status = PlanStatus::Solved;
          result.lower_bound = result.makespan;
        } else {
          result.status = PlanStatus::Infeasible;
          result.message = "no complete plan in the decision graph";
        }
        break;
      case SearchOutcome::End::Timeout:
      case SearchOutcome::End::Budget:  // only the probe has a budget, and it never ends here
      case SearchOutcome::End::OutOfMemory: {
        const bool memory = out.end == SearchOutcome::End::OutOfMemory;
        result.lower_bound =
            std::max(out.rootBound, havePlan ? std::min(result.makespan, out.openBound) : out.openBound);
        if (!std::isfinite(result.lower_bound)) result.lower_bound = out.rootBound;
        if (memory) {
          // The status says what stopped the search (MODEL.md "Plan file": out_of_memory carries
          // no checked trips). The best plan's makespan stays in the stats.
          result.status = PlanStatus::OutOfMemory;
          if (havePlan) bestMakespan = result.makespan;
          result.message =
              "memory budget reached; " + (havePlan ? "the best plan so far (from " + source + ", makespan " +
                                                          std::to_string(result.makespan) + ") is not returned"
                                                    : std::string("no plan found"));
          result.trips.clear();
          result.makespan = 0;
        } else {
          result.status = PlanStatus::Timeout;
          result.message = "time limit reached; " +
                           (havePlan ? "returning the best plan so far (from " + source + ")" : "no plan found");
        }
        break;
      }
    }

    AStarStats st;
    st.heuristic = opt.heuristic;
    st.stopped_by = endName(out.end);
    st.incumbent_source = source;
    st.seeds = seeds;
    st.probe = probeStats;
    st.fallback = fallbackStats;
    st.search = out;
    st.search_threads = settings.threads;
    st.best_makespan = bestMakespan;
    st.seeded_s = seededAfter;
    if (const double m = bestMakespan.value_or(result.makespan); m > 0)
      st.gap = std::max(0.0, (m - result.lower_bound) / m);
    result.stats = statsJson(st);
    return result;
  }

 private:
  // The plan of a goal found by the search: its decisions replayed from the real root (the table
  // holds canonical states, whose robot order may differ; the trips' times do not).
  static std::vector<Trip> replayActions(const DecisionSuccessors& successors, const DecisionState& root,
                                         const std::vector<int>& actions, double makespan) {
    DecisionState s = root;
    std::vector<Trip> trips = successors.replay(s, actions, "astar");
    if (!s.done() || s.makespan != makespan)
      throw std::logic_error("astar: the replayed plan differs from the goal the search found");
    return trips;
  }
};

const RegisterPlanner aStarRegistration{{
    "astar",
    "paper Sec. IV-A: exact A* over decision epochs (hash-distributed with --threads > 1), seeded with greedy and beam",
    {.exact = true, .threads = true, .seeded = false, .max_exits = 0, .max_objects = ObjectSet::kInlineBits},
    AStarOptions::schema(),
    [] { return std::make_unique<AStarPlanner>(); },
}};

}  // namespace
}  // namespace mrcr
