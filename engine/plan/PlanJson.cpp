// Reading and writing mrcr-plan/1 files (MODEL.md "Plan file"). Fields are written in the order
// MODEL.md shows, one trip per line, with every double in full (shortest round-trip) precision.
#include "engine/plan/PlanJson.hpp"

#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>

#include "engine/model/InputError.hpp"
#include "instances/io/AtomicFile.hpp"
#include "instances/io/JsonFields.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kPlanFormat = "mrcr-plan/1";

ordered_json legToJson(const std::vector<Waypoint>& leg) {
  ordered_json out = ordered_json::array();
  for (const Waypoint& w : leg) out.push_back({w.p.x(), w.p.y(), w.t});
  return out;
}

ordered_json tripToJson(const Trip& t) {
  ordered_json j;
  j["robot"] = t.robot;
  j["object"] = t.object;
  j["exit"] = t.exit;
  j["grasp"] = {t.grasp.x(), t.grasp.y()};
  j["path"] = legToJson(t.path);
  j["lift"] = t.lift;
  j["return"] = legToJson(t.ret);
  j["drop"] = {t.drop_start, t.drop_end};
  return j;
}

// Structural reading through the one strict field reader (JsonFields): messages
// "<source>: <field path>: <what is wrong>", unknown fields refused (MODEL.md "Plan file").
std::vector<Waypoint> legOf(const JsonFields& f, const char* key) {
  const json& a = f.array(key);
  std::vector<Waypoint> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const json& w = a[i];
    const std::string at = std::string(key) + "[" + std::to_string(i) + "]";
    if (!w.is_array() || w.size() != 3 || !w[0].is_number() || !w[1].is_number() || !w[2].is_number())
      f.fail(at.c_str(), "expected [x, y, t]");
    out.push_back({Vec2(w[0].get<double>(), w[1].get<double>()), w[2].get<double>()});
  }
  return out;
}

Trip tripOf(const JsonFields& f) {
  f.rejectUnknown({"robot", "object", "exit", "grasp", "path", "lift", "return", "drop"});
  Trip t;
  t.robot = f.intValue("robot");
  t.object = f.intValue("object");
  t.exit = f.intValue("exit");
  const auto g = f.numberPair("grasp");
  t.grasp = Vec2(g[0], g[1]);
  t.path = legOf(f, "path");
  t.lift = f.number("lift");
  t.ret = legOf(f, "return");
  const auto d = f.numberPair("drop");
  t.drop_start = d[0];
  t.drop_end = d[1];
  return t;
}

Plan planOf(const json& j, const std::string& source) {
  const JsonFields f(j, source, "");
  f.rejectUnknown({"format", "instance", "robots", "planner", "status", "separated", "makespan", "lower_bound",
                   "single_robot_optimum", "stats", "trips"});
  const std::string format = f.string("format");
  if (format != kPlanFormat)
    f.fail("format", "expected \"" + std::string(kPlanFormat) + "\", got \"" + shownText(format) + "\"");
  Plan p;
  p.instance = f.string("instance");
  p.robots = f.intValue("robots");
  p.planner = f.string("planner");
  const std::string status = f.string("status");
  try {
    p.status = planStatusFromString(status);
  } catch (const InputError& e) {
    f.fail("status", e.what());
  }
  // MODEL.md "Robot-robot separation": absent means false (the paper's planning model).
  if (f.has("separated")) p.separated = f.boolean("separated");
  p.makespan = f.number("makespan");
  p.lower_bound = f.number("lower_bound");
  if (f.has("single_robot_optimum") && !j["single_robot_optimum"].is_null())
    p.single_robot_optimum = f.number("single_robot_optimum");
  if (f.has("stats")) p.stats = f.object("stats").json();
  const json& trips = f.array("trips");
  for (std::size_t i = 0; i < trips.size(); ++i)
    p.trips.push_back(tripOf(JsonFields(trips[i], source, "trips[" + std::to_string(i) + "]")));
  return p;
}

ordered_json planToOrderedJson(const Plan& plan) {
  ordered_json j;
  j["format"] = kPlanFormat;
  j["instance"] = plan.instance;
  j["robots"] = plan.robots;
  j["planner"] = plan.planner;
  j["status"] = toString(plan.status);
  // Written only when claimed, so that the plans of the paper's model keep their bytes.
  if (plan.separated) j["separated"] = true;
  j["makespan"] = plan.makespan;
  j["lower_bound"] = plan.lower_bound;
  j["single_robot_optimum"] = plan.single_robot_optimum ? ordered_json(*plan.single_robot_optimum) : ordered_json();
  j["stats"] = plan.stats;
  j["trips"] = ordered_json::array();
  for (const Trip& t : plan.trips) j["trips"].push_back(tripToJson(t));
  return j;
}

// The file text: one field per line, one trip per line (a plan of 200 trips stays readable
// and diffable, which neither a one-line nor a fully indented dump is).
std::string planToText(const Plan& plan) {
  const ordered_json j = planToOrderedJson(plan);
  std::ostringstream out;
  out << "{";
  bool first = true;
  for (const auto& item : j.items()) {
    out << (first ? "\n  " : ",\n  ") << json(item.key()).dump() << ": ";
    first = false;
    if (item.key() != "trips" || item.value().empty()) {
      out << item.value().dump();
      continue;
    }
    out << "[";
    for (std::size_t i = 0; i < item.value().size(); ++i) out << (i ? ",\n    " : "\n    ") << item.value()[i].dump();
    out << "\n  ]";
  }
  out << "\n}\n";
  return out.str();
}

}  // namespace

nlohmann::json planToJson(const Plan& plan) { return nlohmann::json(planToOrderedJson(plan)); }

Plan planFromJson(const nlohmann::json& j, const std::string& source) { return planOf(j, source); }

Plan loadPlan(const std::string& path) { return planFromJson(loadJsonFile(path), path); }

void savePlan(const Plan& plan, const std::string& path) {
  // A plan with a non-finite number would be written as `null` and refused by the validator:
  // refuse it here instead, naming the field (the instance's ranges keep this from happening).
  const auto finite = [&](double x, const std::string& field) {
    if (!std::isfinite(x)) throw InputError(path + ": refusing to write a plan whose " + field + " is not finite");
  };
  finite(plan.makespan, "makespan");
  finite(plan.lower_bound, "lower_bound");
  if (plan.single_robot_optimum) finite(*plan.single_robot_optimum, "single_robot_optimum");
  for (std::size_t i = 0; i < plan.trips.size(); ++i) {
    const Trip& t = plan.trips[i];
    const std::string where = "trips[" + std::to_string(i) + "]";
    for (double x : {t.grasp.x(), t.grasp.y(), t.lift, t.drop_start, t.drop_end}) finite(x, where);
    for (const auto* leg : {&t.path, &t.ret})
      for (const Waypoint& w : *leg)
        for (double x : {w.p.x(), w.p.y(), w.t}) finite(x, where);
  }
  writeFileAtomically(path, planToText(plan));
}

}  // namespace mrcr
