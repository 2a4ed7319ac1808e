// Reading and writing mrcr-plan/1 files (MODEL.md "Plan file"). Fields are written in the order
// MODEL.md shows, one trip per line, with every double in full (shortest round-trip) precision.
#include "engine/plan/PlanJson.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>

#include "engine/model/InputError.hpp"

namespace mrcr {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kFormat = "mrcr-plan/1";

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

// Structural reading with messages "<source>: <field path>: <what is wrong>".
class PlanReader {
 public:
  explicit PlanReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(source_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

  void onlyFields(const json& j, std::initializer_list<const char*> known, const std::string& where) const {
    if (!j.is_object()) fail(where, "expected a JSON object");
    for (const auto& item : j.items()) {
      bool ok = false;
      for (const char* k : known) ok = ok || item.key() == k;
      if (!ok) fail(where, "unknown field '" + item.key() + "'");
    }
  }

  const json& field(const json& j, const char* key, const std::string& where) const {
    const auto it = j.find(key);
    if (it == j.end()) fail(where, std::string("missing field '") + key + "'");
    return *it;
  }

  double number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "expected a number");
    return j.get<double>();
  }

  int integer(const json& j, const std::string& where) const {
    if (!j.is_number_integer()) fail(where, "expected an integer");
    if (j.is_number_unsigned() ? j.get<std::uint64_t>() > std::numeric_limits<int>::max()
                               : j.get<std::int64_t>() < std::numeric_limits<int>::min() ||
                                     j.get<std::int64_t>() > std::numeric_limits<int>::max())
      fail(where, "integer out of range");
    return j.get<int>();
  }

  std::string string(const json& j, const std::string& where) const {
    if (!j.is_string()) fail(where, "expected a string");
    return j.get<std::string>();
  }

  // A fixed-length array of numbers, e.g. [x, y] or [x, y, t].
  template <std::size_t N>
  std::array<double, N> numbers(const json& j, const std::string& where, const char* shape) const {
    if (!j.is_array() || j.size() != N) fail(where, std::string("expected ") + shape);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
      if (!j[i].is_number()) fail(where, std::string("expected ") + shape);
      out[i] = j[i].get<double>();
    }
    return out;
  }

  std::vector<Waypoint> leg(const json& j, const std::string& where) const {
    if (!j.is_array()) fail(where, "expected an array of [x, y, t]");
    std::vector<Waypoint> out;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const auto w = numbers<3>(j[i], where + "[" + std::to_string(i) + "]", "[x, y, t]");
      out.push_back({Vec2(w[0], w[1]), w[2]});
    }
    return out;
  }

  Trip trip(const json& j, const std::string& where) const {
    onlyFields(j, {"robot", "object", "exit", "grasp", "path", "lift", "return", "drop"}, where);
    Trip t;
    t.robot = integer(field(j, "robot", where), where + ".robot");
    t.object = integer(field(j, "object", where), where + ".object");
    t.exit = integer(field(j, "exit", where), where + ".exit");
    const auto g = numbers<2>(field(j, "grasp", where), where + ".grasp", "[x, y]");
    t.grasp = Vec2(g[0], g[1]);
    t.path = leg(field(j, "path", where), where + ".path");
    t.lift = number(field(j, "lift", where), where + ".lift");
    t.ret = leg(field(j, "return", where), where + ".return");
    const auto d = numbers<2>(field(j, "drop", where), where + ".drop", "[start, end]");
    t.drop_start = d[0];
    t.drop_end = d[1];
    return t;
  }

  Plan plan(const json& j) const {
    if (!j.is_object()) fail("", "expected a JSON object");
    onlyFields(j, {"format", "instance", "robots", "planner", "status", "separated", "makespan",
                   "lower_bound", "single_robot_optimum", "stats", "trips"}, "");
    const std::string format = string(field(j, "format", ""), "format");
    if (format != kFormat) fail("format", "expected \"" + std::string(kFormat) + "\", got \"" + format + "\"");
    Plan p;
    p.instance = string(field(j, "instance", ""), "instance");
    p.robots = integer(field(j, "robots", ""), "robots");
    p.planner = string(field(j, "planner", ""), "planner");
    const std::string status = string(field(j, "status", ""), "status");
    try {
      p.status = planStatusFromString(status);
    } catch (const InputError& e) {
      fail("status", e.what());
    }
    // MODEL.md "Robot-robot separation": absent means false (the paper's planning model).
    if (const auto it = j.find("separated"); it != j.end()) {
      if (!it->is_boolean()) fail("separated", "expected true or false");
      p.separated = it->get<bool>();
    }
    p.makespan = number(field(j, "makespan", ""), "makespan");
    p.lower_bound = number(field(j, "lower_bound", ""), "lower_bound");
    if (const auto it = j.find("single_robot_optimum"); it != j.end() && !it->is_null())
      p.single_robot_optimum = number(*it, "single_robot_optimum");
    if (const auto it = j.find("stats"); it != j.end()) {
      if (!it->is_object()) fail("stats", "expected a JSON object");
      p.stats = *it;
    }
    const json& trips = field(j, "trips", "");
    if (!trips.is_array()) fail("trips", "expected an array of trips");
    for (std::size_t i = 0; i < trips.size(); ++i)
      p.trips.push_back(trip(trips[i], "trips[" + std::to_string(i) + "]"));
    return p;
  }

 private:
  std::string source_;
};

ordered_json planToOrderedJson(const Plan& plan) {
  ordered_json j;
  j["format"] = kFormat;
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
    for (std::size_t i = 0; i < item.value().size(); ++i)
      out << (i ? ",\n    " : "\n    ") << item.value()[i].dump();
    out << "\n  ]";
  }
  out << "\n}\n";
  return out.str();
}

}  // namespace

nlohmann::json planToJson(const Plan& plan) { return nlohmann::json(planToOrderedJson(plan)); }

Plan planFromJson(const nlohmann::json& j, const std::string& source) {
  return PlanReader(source).plan(j);
}

Plan loadPlan(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    // what() is "[json.exception.parse_error.101] parse error at line L, column C: ..."
    const std::string what = e.what();
    const auto start = what.find("] ");
    throw InputError(path + ": malformed JSON: " + (start == std::string::npos ? what : what.substr(start + 2)));
  }
  return planFromJson(j, path);
}

void savePlan(const Plan& plan, const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::string text = planToText(plan);
  const std::string tmp =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw InputError(path + ": cannot write");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot write (" + why + ")");
  }
}

}  // namespace mrcr
