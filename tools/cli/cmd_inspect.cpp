// `mrcr inspect INSTANCE [--json]` (MODEL.md "Reachable"): the state at time 0 as the motion oracle
// sees it. For every object: reachable or not with every object present, d(o, S) for the
// reachable ones, and for the unreachable ones the objects that block it.
//
// blocked_by(o) is Blocking.hpp's blockedBy(o, all objects): a set B of other objects, minimal by
// inclusion, whose removal alone makes o reachable (o is reachable once B is gone, and putting
// back any one member of B makes it unreachable again). Among the many such sets it prefers o's
// near neighbours, the objects one would call "in the way". It is empty for reachable objects
// and for an object that is unreachable even alone (walled in by the room itself; such an
// instance is infeasible and `mrcr solve` says so).
//
// Statistics over rooms (blocked share, chain depth, trip cost): `mrcr stats` (cmd_stats.cpp).
//
// Several exits (MODEL.md "Reachable": from the nearest home): reachable means from some home,
// d(o, S) is the nearest home's, blocked_by makes o reachable from some home, and each object
// also lists d(o, S) from every exit's home as the oracle gives it (compute(o, S, e)).
//
// --json prints exactly one line:
//   {"objects": [{"id": 0, "reachable": true, "distance": 4.21, "blocked_by": []}, ...]}
// in file order, with the file's ids (also inside blocked_by); distance is null when unreachable.
// With several exits each object also has "exit" (the nearest home's exit, null when
// unreachable) and "distances" (one per exit, null where unreachable from that home).
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/motion/AllApproachLengths.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "engine/planner/Feasibility.hpp"
#include "instances/generator/Blocking.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tools/cli/Command.hpp"

namespace {

struct InspectArgs {
  std::string instance;
  bool json = false;
};

struct ObjectReport {
  int id = 0;
  bool reachable = false;
  double distance = 0;
  int exit = -1;                 // the nearest home's exit; -1 when unreachable
  std::vector<double> per_exit;  // d(o, S) from each exit's home; infinity where unreachable
  std::vector<int> blocked_by;   // file ids
};

std::vector<ObjectReport> inspect(const mrcr::Instance& instance) {
  const mrcr::ObjectSet all = mrcr::ObjectSet::firstN(instance.size());
  // Every d(o, S) at once, from one shortest-path tree per home (AllApproachLengths.hpp): equal to
  // the oracle's compute(o, all, e).length, without an A* per object and exit.
  const std::vector<std::vector<double>> lengths = mrcr::allApproachLengths(instance, all);
  std::optional<mrcr::MotionOracle> oracle;  // for blocked_by, built at the first unreachable object
  std::vector<ObjectReport> reports;
  for (int o = 0; o < instance.size(); ++o) {
    ObjectReport r;
    r.id = instance.objects[o].id;
    // The nearest home, the lowest exit on ties (as startReachability and the cache's queryNearest).
    for (int e = 0; e < instance.exitCount(); ++e) {
      const double length = lengths[e][o];
      r.per_exit.push_back(length);
      if (std::isfinite(length) && (!r.reachable || length < r.distance)) {
        r.reachable = true;
        r.distance = length;
        r.exit = e;
      }
    }
    if (!r.reachable)
      for (int b : mrcr::blockedBy(oracle ? *oracle : oracle.emplace(instance), o, all))
        r.blocked_by.push_back(instance.objects[b].id);
    reports.push_back(std::move(r));
  }
  return reports;
}

std::string jsonNumberOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x).dump() : "null"; }

// The spacing of the documented format above ("key": value, ", " between items) rather than nlohmann's
// compact dump; numbers still go through nlohmann so they print the shortest exact decimal.
std::string toJsonLine(const std::vector<ObjectReport>& reports, bool several_exits) {
  std::string out = "{\"objects\": [";
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const ObjectReport& r = reports[i];
    out += i ? ", " : "";
    out += "{\"id\": " + std::to_string(r.id) + ", \"reachable\": " + (r.reachable ? "true" : "false") +
           ", \"distance\": " + (r.reachable ? nlohmann::json(r.distance).dump() : "null") + ", \"blocked_by\": [";
    for (std::size_t k = 0; k < r.blocked_by.size(); ++k) out += (k ? ", " : "") + std::to_string(r.blocked_by[k]);
    out += "]";
    if (several_exits) {
      out += std::string(", \"exit\": ") + (r.reachable ? std::to_string(r.exit) : "null") + ", \"distances\": [";
      for (std::size_t e = 0; e < r.per_exit.size(); ++e) out += (e ? ", " : "") + jsonNumberOrNull(r.per_exit[e]);
      out += "]";
    }
    out += "}";
  }
  return out + "]}";
}

void printTable(const mrcr::Instance& instance, const std::vector<ObjectReport>& reports) {
  int reachable = 0;
  for (const ObjectReport& r : reports) reachable += r.reachable;
  std::printf("%s: %d objects, %d reachable at the start, %d unreachable\n", instance.name.c_str(), instance.size(),
              reachable, instance.size() - reachable);
  // An object over an exit's home blocks every start: say that, not "the walls".
  const std::string covers = mrcr::describeHomeCovers(instance);
  const bool several_exits = instance.exitCount() > 1;
  for (const ObjectReport& r : reports) {
    if (r.reachable && !several_exits) {
      std::printf("  id %3d  reachable    d = %.3f m\n", r.id, r.distance);
      continue;
    }
    if (r.reachable) {
      std::string each;
      for (double d : r.per_exit) {
        char buf[32];
        std::snprintf(buf, sizeof buf, std::isfinite(d) ? "%.3f" : "-", d);
        each += (each.empty() ? "" : ", ") + std::string(buf);
      }
      std::printf("  id %3d  reachable    d = %.3f m from exit %d (per exit: %s)\n", r.id, r.distance, r.exit,
                  each.c_str());
      continue;
    }
    std::string ids;
    for (int b : r.blocked_by) ids += (ids.empty() ? "" : ", ") + std::to_string(b);
    const std::string why = !ids.empty()     ? "blocked by ids " + ids
                            : covers.empty() ? std::string("blocked by the walls (never reachable)")
                                             : "no robot can leave home" + covers;
    std::printf("  id %3d  unreachable  %s\n", r.id, why.c_str());
  }
}

int runInspect(const InspectArgs& a) {
  const mrcr::Instance instance = mrcr::loadInstance(a.instance);
  const std::vector<ObjectReport> reports = inspect(instance);
  if (a.json)
    std::printf("%s\n", toJsonLine(reports, instance.exitCount() > 1).c_str());
  else
    printTable(instance, reports);
  return 0;
}

mrcr::cli::RegisterCommand inspectCommand{
    "inspect", "Reachability at the start, d(o, S) and which objects block which", [](CLI::App& sub) {
      auto a = std::make_shared<InspectArgs>();
      sub.add_option("instance", a->instance, "instance file (mrcr-instance/1)")->required();
      sub.add_flag("--json", a->json,
                   "print {\"objects\": [{\"id\", \"reachable\", \"distance\", \"blocked_by\"}, ...]}");
      return [a] { return runInspect(*a); };
    }};

}  // namespace
