// `mrcr sweep-test-solve` (hidden): a stand-in for `mrcr solve` that misbehaves on purpose, so the
// sweep runner's limits and statuses can be tested without a planner that really runs out of time
// or memory. It takes the options of `mrcr solve`; planners named test-*
// misbehave as below, any other planner is solved for real. Tests point MRCR_SWEEP_SOLVER at a
// wrapper that turns `solve` into `sweep-test-solve` (docs/experiments.md "Testing the runner").
//   test-sleep       forks a helper into its group, writes the helper's pid to PLAN.helper, then
//                    both sleep and ignore the time limit: the runner must stop the whole group
//   test-hog         a forked helper allocates and touches memory without end: the group's
//                    resident size, not the leader's, must trip the memory limit
//   test-crash       abort()s
//   test-infeasible  writes a plan with status infeasible
//   test-invalid     a real greedy plan with its last trip dropped (the validator must reject it)
//   test-slow        sleeps 0.3 s, then greedy: runs long enough to be killed in the middle
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "engine/plan/PlanJson.hpp"
#include "engine/planner/Solve.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tools/cli/Command.hpp"

namespace {

struct TestSolveArgs {
  std::string instance, output, planner = "greedy", lookahead = "on";
  int robots = 2, threads = 1;
  double time_limit = 300, memory_mb = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> options;  // accepted and ignored: test planners have none
};

[[noreturn]] void sleepForever() {
  std::signal(SIGTERM, SIG_IGN);  // a planner that does not stop: only SIGKILL ends it
  for (;;) ::pause();
}

[[noreturn]] void hogForever() {
  constexpr std::size_t kChunk = 16u << 20;
  std::vector<char*> chunks;
  for (;;) {
    if (chunks.size() < 256) {  // 4 GiB at most, in case no limit is set
      char* chunk = static_cast<char*>(std::malloc(kChunk));
      if (chunk) std::memset(chunk, 1, kChunk);  // touched, so it counts as resident
      chunks.push_back(chunk);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
}

// Planners named test-* that end up here plan with greedy.
int realSolve(const TestSolveArgs& a, bool drop_last_trip) {
  const mrcr::Instance instance = mrcr::loadInstance(a.instance);
  mrcr::SolveSettings st;
  st.planner = a.planner.rfind("test-", 0) == 0 ? "greedy" : a.planner;
  st.request.robots = a.robots;
  st.request.lookahead = a.lookahead == "on";
  st.request.seed = a.seed;
  st.request.limits = {a.time_limit, a.memory_mb, a.threads};
  mrcr::SolveOutcome out = mrcr::solveInstance(instance, st);
  if (drop_last_trip && !out.plan.trips.empty()) {
    // Only "an object is never lifted" is wrong: makespan and bounds are made to fit the rest.
    out.plan.trips.pop_back();
    out.plan.makespan = 0;
    for (const mrcr::Trip& t : out.plan.trips) out.plan.makespan = std::max(out.plan.makespan, t.drop_end);
    out.plan.lower_bound = 0;
    out.plan.single_robot_optimum.reset();
  }
  out.plan.planner = a.planner;
  mrcr::savePlan(out.plan, a.output);
  std::cout << out.summary << "\n";
  return 0;
}

int runTestSolve(const TestSolveArgs& a) {
  if (a.planner == "test-sleep") {
    const pid_t helper = ::fork();
    if (helper == 0) sleepForever();
    std::ofstream(a.output + ".helper") << helper << "\n";
    sleepForever();
  }
  if (a.planner == "test-hog") {
    const pid_t helper = ::fork();
    if (helper == 0) hogForever();
    ::waitpid(helper, nullptr, 0);
    return 1;
  }
  if (a.planner == "test-crash") std::abort();
  if (a.planner == "test-infeasible") {
    mrcr::Plan plan;
    plan.instance = mrcr::loadInstance(a.instance).name;
    plan.robots = a.robots;
    plan.planner = a.planner;
    plan.status = mrcr::PlanStatus::Infeasible;
    mrcr::savePlan(plan, a.output);
    return 0;
  }
  if (a.planner == "test-slow") std::this_thread::sleep_for(std::chrono::milliseconds(300));
  return realSolve(a, a.planner == "test-invalid");
}

mrcr::cli::RegisterCommand sweepTestSolveCommand{
    "sweep-test-solve", "(internal) `mrcr solve` with misbehaving test-* planners, for runner tests",
    [](CLI::App& sub) {
      sub.group("");  // hidden from `mrcr --help`
      auto a = std::make_shared<TestSolveArgs>();
      sub.add_option("instance", a->instance)->required();
      sub.add_option("-o,--output", a->output)->required();
      sub.add_option("-k,--robots", a->robots);
      sub.add_option("-p,--planner", a->planner);
      sub.add_option("--lookahead", a->lookahead);
      sub.add_option("--time-limit", a->time_limit);
      sub.add_option("--memory-limit", a->memory_mb);
      sub.add_option("--threads", a->threads);
      sub.add_option("--seed", a->seed);
      sub.add_option("--option", a->options);
      return [a] { return runTestSolve(*a); };
    }};

}  // namespace
