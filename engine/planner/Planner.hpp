// Planner: the one interface every MRCR planner implements (OMPL's Planner + termination
// condition; Fast Downward's search engines registered by name). A planner gets the problem
// (instance + shared motion-cost cache), a request (k, lookahead, seed, options, limits) and a
// Termination; it returns trips that satisfy MODEL.md and its own statistics.
// Adding a planner: one file in engine/planners/ and one line in PlannerRegistry.cpp.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/plan/Plan.hpp"
#include "engine/planner/Termination.hpp"
#include "parallel/MotionCostCache.hpp"

namespace mrcr {

struct Problem {
  const Instance& instance;
  MotionCostCache& motion;
};

struct SolveRequest {
  int robots = 2;                 // k
  bool lookahead = true;          // paper Sec. IV "With Lookahead"
  std::uint64_t seed = 1;         // for randomised planners (mcts)
  Limits limits;
  nlohmann::json options = nlohmann::json::object();  // planner-specific, documented per planner
};

struct SolveResult {
  PlanStatus status = PlanStatus::Solved;
  std::vector<Trip> trips;        // in dispatch order; object fields are file ids
  double makespan = 0;            // largest drop_end of `trips`
  double lower_bound = 0;         // the planner's own proven bound, 0 if none
  nlohmann::json stats = nlohmann::json::object();
  std::string message;            // why infeasible / out of memory / timed out
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual SolveResult solve(const Problem& problem, const SolveRequest& request,
                            const Termination& termination) = 0;
};

// Options are checked without solving (`mrcr solve` before it starts, the sweep config check
// before anything is created): `checkOptions` throws the InputError the planner's solve() would.
using OptionCheck = std::function<void(const nlohmann::json& options)>;

struct PlannerInfo {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Planner>()> make;
  OptionCheck checkOptions;
  // The most objects the planner takes; 0 for no limit. The exact planners keep fixed-width
  // encodings on their hot paths (engine/model/ObjectSet.hpp) and refuse wider instances.
  int max_objects = 0;
};

// For planners without options: throws InputError naming the first key given, so that a typo
// in `--option` is never silently ignored. Planners with options check their own keys.
void requireNoOptions(const nlohmann::json& options, const std::string& planner);

// All registered planners, in registration order.
const std::vector<PlannerInfo>& plannerRegistry();
// The planner called `name`; throws InputError naming the known planners.
std::unique_ptr<Planner> makePlanner(const std::string& name);
// Throws InputError when `name` is unknown ("--planner: ...") or `options` are not what it takes.
void checkPlannerOptions(const std::string& name, const nlohmann::json& options);
// Throws InputError when planner `name` has a max_objects below the instance's object count.
void checkPlannerWidth(const std::string& name, const Instance& instance);
// "greedy, crp-dp, ...": for messages naming the known planners.
std::string knownPlanners();

}  // namespace mrcr
