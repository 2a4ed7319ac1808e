// The planners' declarations (engine/planner/Planner.hpp, PlannerOptions.hpp): the option schema
// and its one parser (defaults, ranges, unknown keys, type errors), self-registration (every
// planner of the README appears; a planner declared in this file registers too and runs through
// solveInstance), a stop from outside reaching a solve's phases, and `mrcr planners [NAME]`.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "engine/model/InputError.hpp"
#include "engine/planner/Planner.hpp"
#include "engine/planner/PlannerStats.hpp"
#include "engine/planner/Solve.hpp"
#include "engine/planners/GreedyRule.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/RunCli.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;

namespace {

const OptionSchema& testSchema() {
  static const OptionSchema schema = {
      OptionSpec::flag("fast", false, "a flag"),
      OptionSpec::integer("count", 3, 1, 10, "an int in 1..10"),
      OptionSpec::integer("depth", 0, 0, "an int >= 0"),
      OptionSpec::number("rate", 0.5, 0, 1, "a number in 0..1"),
      OptionSpec::oneOf("mode", "a", {"a", "b"}, "a or b"),
      OptionSpec::text("label", "x", "any text but 'bad'",
                       [](const std::string& v) { return v == "bad" ? std::string("--option label: not bad") : ""; }),
  };
  return schema;
}

std::string refusal(const nlohmann::json& given) {
  try {
    parsePlannerOptions("probe", testSchema(), given);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A planner declared in a test file: it registers like the engine's, and reports what it was
// given (its options and the seed) in typed stats through the one writer.
struct ProbeStats {
  long long count = 0;
  std::string mode;
  std::optional<bool> fast;  // only when true
  template <class F>
  void fields(F&& f) const {
    f("probe_count", count);
    f("probe_mode", mode);
    f("probe_fast", fast);
  }
};

class ProbePlanner final : public Planner {
 public:
  SolveResult solve(const Problem& problem, const SolveRequest& request, const PlannerOptions& options,
                    const Termination& term) override {
    SolveResult r;
    const TimingModel model(problem.motion, request.lookahead);
    DecisionState state = DecisionState::initial(request.robots, problem.instance.size());
    if (!completeGreedily(model, state, r.trips)) r.status = PlanStatus::Infeasible;
    r.makespan = state.makespan;
    ProbeStats s{options.integer("count"), options.text("mode"), {}};
    if (options.flag("fast")) s.fast = true;
    r.stats = statsJson(s);
    // A planner must honour a stop: with one requested, say so.
    if (term.expired()) r.status = PlanStatus::Timeout;
    return r;
  }
};

const RegisterPlanner probe{{
    "test-probe",
    "a planner declared in tests/test_planner_registry.cpp",
    {.exact = false, .threads = false, .seeded = false},
    testSchema(),
    [] { return std::make_unique<ProbePlanner>(); },
}};

}  // namespace

TEST_CASE("option schema: defaults fill what is not given", "[planner-options]") {
  const PlannerOptions o = parsePlannerOptions("probe", testSchema(), nlohmann::json::object());
  CHECK_FALSE(o.flag("fast"));
  CHECK(o.integer("count") == 3);
  CHECK(o.integer("depth") == 0);
  CHECK(o.number("rate") == 0.5);
  CHECK(o.text("mode") == "a");
  CHECK(o.text("label") == "x");
  CHECK(o.values().size() == testSchema().size());
  // Given values replace defaults; an integer given for a double is the double it means.
  const PlannerOptions g = parsePlannerOptions(
      "probe", testSchema(), {{"fast", true}, {"count", 10}, {"rate", 1}, {"mode", "b"}, {"depth", 1LL << 40}});
  CHECK(g.flag("fast"));
  CHECK(g.integer("count") == 10);
  CHECK(g.integer("depth") == (1LL << 40));
  CHECK(g.number("rate") == 1.0);
  CHECK(g.values()["rate"].is_number_float());
  CHECK(g.text("mode") == "b");
  // Reading an option as the wrong type is a planner bug, not bad input.
  CHECK_THROWS_AS(g.integer("mode"), std::logic_error);
  CHECK_THROWS_AS(g.flag("undeclared"), std::logic_error);
}

TEST_CASE("option schema: ranges are inclusive and checked", "[planner-options]") {
  CHECK(refusal({{"count", 1}}).empty());
  CHECK(refusal({{"count", 10}}).empty());
  CHECK(refusal({{"count", 0}}) == "--option count: planner probe expects an integer from 1 to 10, got 0");
  CHECK(refusal({{"count", 11}}) == "--option count: planner probe expects an integer from 1 to 10, got 11");
  CHECK(refusal({{"depth", -1}}) == "--option depth: planner probe expects an integer >= 0, got -1");
  CHECK_THAT(refusal({{"depth", 18446744073709551615ULL}}), Catch::Contains("expects an integer >= 0"));
  CHECK(refusal({{"rate", 1.5}}) == "--option rate: planner probe expects a finite number from 0 to 1, got 1.5");
  CHECK(refusal({{"mode", "c"}}) == "--option mode: planner probe expects a or b, got c");
  CHECK(refusal({{"label", "bad"}}) == "--option label: not bad");
}

TEST_CASE("option schema: type errors name the option and the type", "[planner-options]") {
  CHECK(refusal({{"fast", 1}}) == "--option fast: planner probe expects true or false, got 1");
  CHECK(refusal({{"count", 2.5}}) == "--option count: planner probe expects an integer from 1 to 10, got 2.5");
  CHECK(refusal({{"count", "3"}}) == "--option count: planner probe expects an integer from 1 to 10, got 3");
  CHECK(refusal({{"rate", "high"}}) == "--option rate: planner probe expects a finite number from 0 to 1, got high");
  CHECK(refusal({{"mode", 1}}) == "--option mode: planner probe expects a or b, got 1");
  CHECK(refusal({{"label", true}}) == "--option label: planner probe expects a string, got true");
  CHECK_THAT(refusal(nlohmann::json::array()), Catch::Contains("expected an object"));
}

TEST_CASE("option schema: an unknown key is refused, naming the known ones", "[planner-options]") {
  CHECK(refusal({{"cuont", 3}}) ==
        "--option cuont: unknown option of planner probe (known: fast, count, depth, rate, mode, label)");
  // A key that is not printable text comes back bounded and escaped, on one line.
  const std::string shown = refusal({{std::string(500, 'k') + "\n", 1}});
  CHECK(shown.find('\n') == std::string::npos);
  CHECK(shown.size() < 300);
  try {
    parsePlannerOptions("plain", {}, {{"x", 1}});
    FAIL("an option of a planner without options was accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "--option x: planner plain takes no options");
  }
}

TEST_CASE("every planner registers itself, by name, with its options checked in one place", "[registry]") {
  std::set<std::string> names;
  for (const auto& p : plannerRegistry()) names.insert(p.name);
  for (const char* name : {"astar", "beam", "crp-dp", "dp", "dp-pareto", "greedy", "mcts", "test-probe"}) {
    INFO(name);
    CHECK(names.count(name) == 1);
  }
  CHECK(std::is_sorted(plannerRegistry().begin(), plannerRegistry().end(),
                       [](const PlannerInfo& a, const PlannerInfo& b) { return a.name < b.name; }));
  CHECK(plannerInfo("astar").capabilities.exact);
  CHECK(plannerInfo("mcts").capabilities.seeded);
  CHECK_THROWS_WITH(plannerInfo("nope"), Catch::StartsWith("--planner: unknown planner 'nope' (known: astar, "));
  CHECK_THROWS_WITH(checkPlannerOptions("greedy", {{"a", 1}}), "--option a: planner greedy takes no options");
  CHECK_THROWS_WITH(checkPlannerOptions("astar", {{"incumbent", "greedy,bogus"}}),
                    Catch::StartsWith("--option incumbent: unknown planner 'bogus'"));
  CHECK_THROWS_WITH(checkPlannerOptions("astar", {{"incumbent", "astar"}}),
                    "--option incumbent: astar cannot seed itself");
  CHECK_NOTHROW(checkPlannerOptions("astar", {{"incumbent", "greedy,crp-dp"}, {"heuristic", "paper"}}));
  CHECK_THROWS_AS(RegisterPlanner({"greedy", "a second greedy", {}, {}, [] { return std::unique_ptr<Planner>(); }}),
                  std::logic_error);
}

TEST_CASE("a planner declared in a test file solves through solveInstance with its typed stats", "[registry]") {
  const Instance in = generateInstance({LayoutKind::Scattered, 6, 1, ExitWidth::Narrow}).instance;
  const Plan plan = test::solveValidated(in, {.planner = "test-probe", .options = {{"count", 7}, {"fast", true}}});
  CHECK(plan.status == PlanStatus::Solved);
  CHECK(plan.stats["probe_count"] == 7);
  CHECK(plan.stats["probe_mode"] == "a");
  CHECK(plan.stats["probe_fast"] == true);
  // The greedy rule is the greedy planner's: the probe's plan is greedy's.
  CHECK(plan.makespan == test::solveValidated(in, {.planner = "greedy"}).makespan);
  const Plan plain = test::solveValidated(in, {.planner = "test-probe"});
  CHECK_FALSE(plain.stats.contains("probe_fast"));  // an empty optional is left out
}

TEST_CASE("a stop from outside reaches every phase of a solve", "[registry][termination]") {
  const Instance in = generateInstance({LayoutKind::Pile, 10, 2, ExitWidth::Narrow}).instance;
  SECTION("requested before: T1 and the planner both stop") {
    const Termination outside(Limits{});
    outside.requestStop();
    SolveSettings st;
    st.planner = "test-probe";
    st.stop = &outside;
    const SolveOutcome out = solveInstance(in, st);
    CHECK(out.plan.stats["t1_status"] == "timeout");
    CHECK(out.plan.status == PlanStatus::Timeout);
  }
  SECTION("requested from another thread while mcts searches: it completes greedily, status timeout") {
    const Termination outside(Limits{});
    SolveSettings st;
    st.planner = "mcts";
    st.t1_time_share = 0;
    // Far more iterations than fit in the test's life: only the stop can end the tree.
    st.request.options = {{"iterations", 1'000'000'000}};
    st.request.limits.time_s = 3600;
    st.stop = &outside;
    std::thread stopper([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      outside.requestStop();
    });
    const SolveOutcome out = solveInstance(in, st);
    stopper.join();
    CHECK(out.plan.status == PlanStatus::Timeout);
    // Whenever the stop came (even before the tree started), the greedy rule made the rest.
    CHECK(out.plan.stats["greedy_decisions"].get<int>() >= 1);
    REQUIRE(out.plan.trips.size() == in.objects.size());
    CHECK(validatePlan(in, out.plan).valid());
  }
}

TEST_CASE("mrcr planners lists every planner; mrcr planners NAME prints its options table", "[registry][cli]") {
  const auto all = test::runCli({"planners"});
  REQUIRE(all.exit_code == 0);
  for (const auto& p : plannerRegistry()) {
    if (p.name.rfind("test-", 0) == 0) continue;  // this file's planner is not in the binary
    CHECK_THAT(all.out, Catch::Contains(p.name + " ") && Catch::Contains(p.description));
  }
  const auto astar = test::runCli({"planners", "astar"});
  REQUIRE(astar.exit_code == 0);
  CHECK_THAT(astar.out, Catch::Contains("capabilities: exact,threads"));
  for (const auto& o : plannerInfo("astar").options)
    CHECK_THAT(astar.out, Catch::Matches("[\\s\\S]*\\n  " + o.name + " +" + toString(o.type) + " [\\s\\S]*"));
  CHECK_THAT(astar.out, Catch::Contains("1..1000000"));
  CHECK_THAT(test::runCli({"planners", "greedy"}).out, Catch::Contains("options: none"));
  const auto unknown = test::runCli({"planners", "nope"});
  CHECK(unknown.exit_code == 2);
  CHECK(test::lineCount(unknown.err) == 1);
  CHECK_THAT(unknown.err, Catch::Contains("unknown planner 'nope'"));
}

// One row of the README's planners table, "| `name` | ... | options cell |": its name and last
// cell. Parsed by hand: std::regex makes GCC 12 report libstdc++'s regex automaton as maybe used
// uninitialized under -fsanitize=address (a false positive, GCC bug 105616).
namespace {
std::optional<std::pair<std::string, std::string>> plannerRow(const std::string& line) {
  if (line.rfind("| `", 0) != 0 || line.size() < 6 || line.compare(line.size() - 2, 2, " |") != 0) return std::nullopt;
  const std::size_t close = line.find('`', 3);
  if (close == std::string::npos || line.compare(close, 3, "` |") != 0) return std::nullopt;
  const std::string name = line.substr(3, close - 3);
  if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos)
    return std::nullopt;
  const std::string body = line.substr(0, line.size() - 2);
  const std::size_t last = body.rfind(" | ");
  if (last == std::string::npos || last <= close + 1) return std::nullopt;
  return std::make_pair(name, body.substr(last + 3));
}
}  // namespace

TEST_CASE("the README's planners table is the registry's", "[registry]") {
  std::ifstream readme(std::string(MRCR_SOURCE_DIR) + "/README.md");
  REQUIRE(readme);
  std::set<std::string> rows;
  bool inTable = false;
  std::map<std::string, std::string> optionCells;
  for (std::string line; std::getline(readme, line);) {
    if (line == "## Planners")
      inTable = true;
    else if (inTable && line.starts_with('#'))
      break;  // the next section: other tables
    if (!inTable) continue;
    if (const auto row = plannerRow(line)) {
      rows.insert(row->first);
      optionCells[row->first] = row->second;
    }
  }
  std::set<std::string> registered;
  for (const auto& p : plannerRegistry())
    if (p.name.rfind("test-", 0) != 0) registered.insert(p.name);
  CHECK(rows == registered);
  // Each declared option is named in its planner's row.
  for (const auto& name : registered)
    for (const auto& o : plannerInfo(name).options) {
      INFO(name << " option " << o.name);
      CHECK_THAT(optionCells[name], Catch::Contains("`" + o.name));
    }
}
