// Planner: the one interface every MRCR planner implements (OMPL's Planner + termination
// condition; Fast Downward's plugins registered by name). A planner gets the problem (instance +
// shared motion-cost cache), a request (k, lookahead, seed, limits), its options checked against
// the schema it declares, and a Termination; it returns trips that satisfy MODEL.md and its own
// statistics (a typed struct written by statsJson, PlannerStats.hpp).
//
// Adding a planner is one file in engine/planners/: the Planner subclass and, at namespace scope,
//   const RegisterPlanner registration{{"name", "description", capabilities, options, make}};
// The planners' library is linked whole-archive (CMakeLists.txt), so the linker keeps the
// registration of a file nothing else refers to.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model/Termination.hpp"
#include "engine/motion/MotionCostCache.hpp"
#include "engine/plan/Plan.hpp"
#include "engine/planner/PlannerOptions.hpp"

namespace mrcr {

struct SingleRobotSolution;  // heuristics/SingleRobotOptimum.hpp

struct Problem {
  const Instance& instance;
  MotionCostCache& motion;
  // T1 as solveInstance computed it for this instance (nullptr: not computed): crp-dp follows it
  // instead of solving the same DP again.
  const SingleRobotSolution* single_robot = nullptr;
};

struct SolveRequest {
  int robots = 2;          // k
  bool lookahead = true;   // paper Sec. IV "With Lookahead"
  std::uint64_t seed = 1;  // for randomised planners (mcts)
  Limits limits;
  nlohmann::json options = nlohmann::json::object();  // as given; checked against the planner's schema
};

struct SolveResult {
  PlanStatus status = PlanStatus::Solved;
  std::vector<Trip> trips;                          // in dispatch order; object fields are file ids
  double makespan = 0;                              // largest drop_end of `trips`
  double lower_bound = 0;                           // the planner's own proven bound, 0 if none
  nlohmann::json stats = nlohmann::json::object();  // statsJson of the planner's typed stats
  std::string message;                              // why infeasible / out of memory / timed out
};

class Planner {
 public:
  virtual ~Planner() = default;
  // `options` holds every declared option, given or defaulted (runPlanner checks them).
  virtual SolveResult solve(const Problem& problem, const SolveRequest& request, const PlannerOptions& options,
                            const Termination& termination) = 0;
};

// What a planner guarantees and supports, for `mrcr planners` and for solveInstance's checks.
struct PlannerCapabilities {
  bool exact = false;    // status solved means no plan of the model's decision epochs is shorter
  bool threads = false;  // uses --threads > 1 (TBB or its own workers)
  bool seeded = false;   // randomised: the plan depends on --seed
  // Exits an instance may have (MODEL.md "Instance"); 0 for no limit. A planner whose search or
  // cost model assumes one home keeps 1 and is refused several.
  int max_exits = 1;
  bool separation = true;  // its trips may be re-timed by --separation on (MODEL.md "Robot-robot separation")
  // The most objects it takes; 0 for no limit. The exact planners keep fixed-width encodings on
  // their hot paths (engine/model/ObjectSet.hpp) and refuse wider instances.
  int max_objects = 0;
};

struct PlannerInfo {
  std::string name;
  std::string description;
  PlannerCapabilities capabilities;
  OptionSchema options;
  std::function<std::unique_ptr<Planner>()> make;
};

// One at namespace scope in each planner's file: adds it to the registry during static
// initialisation. Two planners of one name are a programming error (std::logic_error).
struct RegisterPlanner {
  explicit RegisterPlanner(PlannerInfo info);
};

// All registered planners, by name.
const std::vector<PlannerInfo>& plannerRegistry();
// The planner called `name`; throws InputError "--planner: unknown planner ..." naming the known ones.
const PlannerInfo& plannerInfo(const std::string& name);
// Throws InputError when `name` is unknown or `options` are not what it declares.
void checkPlannerOptions(const std::string& name, const nlohmann::json& options);
// The planner called `name` on `request` (its options checked first: InputError).
SolveResult runPlanner(const std::string& name, const Problem& problem, const SolveRequest& request,
                       const Termination& termination);
// "astar, crp-dp, ...": for messages naming the known planners.
std::string knownPlanners();

}  // namespace mrcr
