// mrcr solve: plan one instance with one planner and write a mrcr-plan/1 file (README "Using it").
#include <algorithm>
#include <array>
#include <iostream>
#include <memory>

#include "engine/model/InputError.hpp"
#include "engine/plan/PlanJson.hpp"
#include "engine/planner/Solve.hpp"
#include "instances/io/InstanceIO.hpp"
#include "instances/io/JsonFile.hpp"
#include "tools/cli/Command.hpp"
#include "tools/cli/NumberOption.hpp"

namespace {

using mrcr::cli::integerIn;
using mrcr::cli::realIn;
using mrcr::cli::seedValue;

struct SolveArgs {
  std::string instance, output, planner = "greedy", lookahead = "on", separation = "off", t1 = "auto";
  int robots = 2, threads = 1;
  double time_limit = 300, memory_mb = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> options;
};

nlohmann::json parseOptions(const std::vector<std::string>& kvs) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& kv : kvs) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw mrcr::InputError("--option: expected KEY=VALUE, got '" + mrcr::shownText(kv) + "'");
    const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
    if (j.contains(key)) throw mrcr::InputError("--option " + mrcr::shownText(key) + ": given twice");
    // Numbers and booleans keep their type; anything else is a string (parsed with the engine's
    // bounded JSON reader: a value is never a deep document).
    nlohmann::json parsed;
    try {
      parsed = mrcr::parseJson(value, "--option " + key);
    } catch (const mrcr::InputError&) {
      parsed = value;
    }
    j[key] = parsed.is_primitive() && !parsed.is_null() && !parsed.is_string() ? parsed : nlohmann::json(value);
  }
  return j;
}

mrcr::cli::RegisterCommand solveCommand{
    "solve", "Plan an instance with a planner and write the plan (mrcr-plan/1)", [](CLI::App& sub) {
      auto a = std::make_shared<SolveArgs>();
      sub.add_option("instance", a->instance, "Instance file (mrcr-instance/1)")->required();
      sub.add_option("-o,--output", a->output, "Plan file to write")->required();
      sub.add_option("-k,--robots", a->robots, "Number of robots k")
          ->check(integerIn(1, mrcr::kMaxRobots))
          ->capture_default_str();
      sub.add_option("-p,--planner", a->planner, "Planner (see `mrcr planners`)")->capture_default_str();
      sub.add_option("--lookahead", a->lookahead, "Lookahead (paper Sec. IV): on|off")
          ->check(CLI::IsMember({"on", "off"}))
          ->capture_default_str();
      sub.add_option("--separation", a->separation,
                     "Robot-robot separation (MODEL.md): on re-times the planner's trips so that robots "
                     "inside stay 2r apart; the plan then says separated: true")
          ->check(CLI::IsMember({"on", "off"}))
          ->capture_default_str();
      // Bounds: a year of wall time, a petabyte of memory, a thousand threads; beyond them a
      // value is a typo, not a wish.
      sub.add_option("--time-limit", a->time_limit, "Wall-time limit in seconds (T1 included)")
          ->check(realIn(0, 3.2e7, true))
          ->capture_default_str();
      sub.add_option("--memory-limit", a->memory_mb, "Memory budget in MB for planner tables (0: none)")
          ->check(realIn(0, 1e9))
          ->capture_default_str();
      sub.add_option("--threads", a->threads, "Worker threads")->check(integerIn(1, 1024))->capture_default_str();
      sub.add_option("--seed", a->seed, "Seed of randomised planners")->check(seedValue())->capture_default_str();
      sub.add_option("--option", a->options, "Planner option KEY=VALUE (repeatable)");
      sub.add_option("--t1", a->t1, "Single-robot optimum: auto (compute if affordable), off, or a known value in s")
          ->capture_default_str();
      return [a]() {
        const mrcr::Instance instance = mrcr::loadInstance(a->instance);
        mrcr::SolveSettings st;
        st.planner = a->planner;
        st.request.robots = a->robots;
        st.request.lookahead = a->lookahead == "on";
        st.separation = a->separation == "on";
        st.request.seed = a->seed;
        st.request.limits = {a->time_limit, a->memory_mb, a->threads};
        st.request.options = parseOptions(a->options);
        if (a->t1 == "off") {
          st.t1_time_share = 0;
        } else if (a->t1 != "auto") {
          std::string text = a->t1;
          if (const std::string why = realIn(0, 1e18, true)(text); !why.empty())
            throw mrcr::InputError("--t1: expected auto, off or seconds: " + why);
          st.t1_given = std::stod(a->t1);
        }
        const mrcr::SolveOutcome out = mrcr::solveInstance(instance, st);
        mrcr::savePlan(out.plan, a->output);
        if (!out.message.empty()) std::cerr << "mrcr solve: " << mrcr::shownText(out.message, 400) << "\n";
        std::cout << out.summary << "\n";
        return 0;
      };
    }};

// `mrcr planners`: one line per planner (name, capabilities, description); `mrcr planners NAME`:
// its capabilities and options table, printed from the registry, so it cannot drift from the code.
std::string capabilityText(const mrcr::PlannerCapabilities& c) {
  std::string s = c.exact ? "exact" : "heuristic";
  if (c.threads) s += ",threads";
  if (c.seeded) s += ",seeded";
  s += ",exits=" + (c.max_exits == 0 ? std::string("any") : std::to_string(c.max_exits));
  if (c.separation) s += ",separation";
  if (c.max_objects > 0) s += ",objects<=" + std::to_string(c.max_objects);
  return s;
}

int listPlanners() {
  std::size_t name = 0, caps = 0;
  for (const auto& p : mrcr::plannerRegistry()) {
    name = std::max(name, p.name.size());
    caps = std::max(caps, capabilityText(p.capabilities).size());
  }
  for (const auto& p : mrcr::plannerRegistry()) {
    const std::string c = capabilityText(p.capabilities);
    std::cout << p.name << std::string(name + 2 - p.name.size(), ' ') << c << std::string(caps + 2 - c.size(), ' ')
              << p.description << "\n";
  }
  return 0;
}

int describePlanner(const std::string& name) {
  const mrcr::PlannerInfo& p = mrcr::plannerInfo(name);
  std::cout << p.name << ": " << p.description << "\n"
            << "capabilities: " << capabilityText(p.capabilities) << "\n";
  if (p.options.empty()) {
    std::cout << "options: none\n";
    return 0;
  }
  std::cout << "options (--option KEY=VALUE):\n";
  std::vector<std::array<std::string, 5>> rows{{"name", "type", "default", "range", "doc"}};
  for (const auto& o : p.options)
    rows.push_back({o.name, mrcr::toString(o.type),
                    o.default_value.is_string() ? o.default_value.get<std::string>() : o.default_value.dump(),
                    o.rangeText(), o.doc});
  std::array<std::size_t, 4> width{};
  for (const auto& r : rows)
    for (std::size_t c = 0; c < width.size(); ++c) width[c] = std::max(width[c], r[c].size());
  for (const auto& r : rows) {
    std::cout << " ";
    for (std::size_t c = 0; c < width.size(); ++c) std::cout << " " << r[c] << std::string(width[c] - r[c].size(), ' ');
    std::cout << " " << r[4] << "\n";
  }
  return 0;
}

mrcr::cli::RegisterCommand planners{
    "planners", "List the registered planners, or show one planner's options", [](CLI::App& sub) {
      auto name = std::make_shared<std::string>();
      sub.add_option("name", *name, "A planner: print its capabilities and options");
      return [name]() { return name->empty() ? listPlanners() : describePlanner(*name); };
    }};

}  // namespace
