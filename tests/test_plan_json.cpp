// mrcr-plan/1 files (engine/plan/PlanJson, MODEL.md "Plan file"): round trip at full precision,
// field order, atomic save, and structural errors that name the file and the field.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/model/InputError.hpp"
#include "engine/plan/PlanJson.hpp"
#include "tests/support/PlanBuilders.hpp"
#include "tests/support/TempFiles.hpp"

using namespace mrcr;
namespace fs = std::filesystem;

namespace {

Plan samplePlan() {
  const Instance in = test::smallInstance({test::box(10, {5, 3}, 1.0, 0.4), test::box(20, {7, 1}, 0.4, 0.4)});
  std::vector<Trip> trips{
      test::makeTrip(in, 0, 10, {in.home(0), {5, 2.45}}, 0.0),
      test::makeTrip(in, 1, 20, {in.home(0), {6.2, 0.7}, {6.45, 1.0}}, 0.1 + 0.2, {{1, 1.0 / 3.0}})};
  test::queueDrops(trips, in.robot.drop_time);
  Plan p = test::makePlan(in, 2, std::move(trips));
  p.planner = "dp";
  p.status = PlanStatus::Timeout;
  p.lower_bound = 1.0 / 7.0;
  p.single_robot_optimum = 2.0 / 3.0 + 1e-13;
  p.stats = {{"wall_s", 0.41}, {"threads", 2}};
  return p;
}

void requireSameLeg(const std::vector<Waypoint>& a, const std::vector<Waypoint>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].p == b[i].p);  // bit-exact: doubles are written in full
    CHECK(a[i].t == b[i].t);
  }
}

void requireSamePlan(const Plan& a, const Plan& b) {
  CHECK(a.instance == b.instance);
  CHECK(a.robots == b.robots);
  CHECK(a.planner == b.planner);
  CHECK(a.status == b.status);
  CHECK(a.separated == b.separated);
  CHECK(a.makespan == b.makespan);
  CHECK(a.lower_bound == b.lower_bound);
  CHECK(a.single_robot_optimum == b.single_robot_optimum);
  CHECK(a.stats == b.stats);
  REQUIRE(a.trips.size() == b.trips.size());
  for (std::size_t i = 0; i < a.trips.size(); ++i) {
    const Trip &x = a.trips[i], &y = b.trips[i];
    CHECK(x.robot == y.robot);
    CHECK(x.object == y.object);
    CHECK(x.exit == y.exit);
    CHECK(x.grasp == y.grasp);
    requireSameLeg(x.path, y.path);
    CHECK(x.lift == y.lift);
    requireSameLeg(x.ret, y.ret);
    CHECK(x.drop_start == y.drop_start);
    CHECK(x.drop_end == y.drop_end);
  }
}

// The message of the InputError that parsing `text` as plan.json raises.
std::string parseError(const std::string& text) {
  try {
    planFromJson(nlohmann::json::parse(text), "plan.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("plan JSON round trip keeps every field bit-exact", "[plan_json]") {
  const Plan p = samplePlan();
  requireSamePlan(p, planFromJson(planToJson(p), "mem"));

  test::TempDir tmp;
  const std::string file = (tmp.path / "plan.json").string();
  savePlan(p, file);
  requireSamePlan(p, loadPlan(file));

  Plan unknown = p;  // unknown T1 is written as null and read back as unknown
  unknown.single_robot_optimum.reset();
  unknown.trips.clear();
  savePlan(unknown, file);
  CHECK(test::readWhole(file).find("\"single_robot_optimum\": null") != std::string::npos);
  requireSamePlan(unknown, loadPlan(file));
}

TEST_CASE("plan file fields come in MODEL.md order, one trip per line", "[plan_json]") {
  test::TempDir tmp;
  const fs::path file = tmp.path / "plan.json";
  savePlan(samplePlan(), file.string());
  const std::string text = test::readWhole(file);
  std::size_t at = 0;
  for (const char* key :
       {"format", "instance", "robots", "planner", "status", "makespan", "lower_bound", "single_robot_optimum", "stats",
        "trips", "robot", "object", "exit", "grasp", "path", "lift", "return", "drop"}) {
    const std::size_t found = text.find(std::string("\"").append(key).append("\""), at);
    INFO(key);
    REQUIRE(found != std::string::npos);
    at = found;
  }
  CHECK(text.find("\"format\": \"mrcr-plan/1\"") != std::string::npos);
  // "{", 10 fields (the last opens the trips), 2 trips, "]" and "}"
  CHECK(std::count(text.begin(), text.end(), '\n') == 1 + 10 + 2 + 2);
}

TEST_CASE("plan JSON: the separated claim round-trips beside status; absent reads as false", "[plan_json]") {
  Plan p = samplePlan();
  test::TempDir tmp;
  const std::string file = (tmp.path / "plan.json").string();
  savePlan(p, file);
  CHECK(test::readWhole(file).find("separated") == std::string::npos);  // false is the default, unwritten
  CHECK_FALSE(loadPlan(file).separated);

  p.separated = true;
  savePlan(p, file);
  const std::string text = test::readWhole(file);
  const std::size_t status = text.find("\"status\""), claim = text.find("\"separated\": true");
  REQUIRE(claim != std::string::npos);
  CHECK(status < claim);
  CHECK(claim < text.find("\"makespan\""));
  requireSamePlan(p, loadPlan(file));

  nlohmann::json j = planToJson(p);
  j["separated"] = false;
  CHECK_FALSE(planFromJson(j, "mem").separated);
  j["separated"] = "yes";
  CHECK(parseError(j.dump()) == "plan.json: separated: expected true or false, got string");
}

TEST_CASE("plan save is atomic and leaves no temporary file", "[plan_json]") {
  test::TempDir tmp;
  const fs::path file = tmp.path / "plan.json";
  savePlan(samplePlan(), file.string());
  Plan other = samplePlan();
  other.planner = "greedy";
  savePlan(other, file.string());  // replaces the old file
  CHECK(loadPlan(file.string()).planner == "greedy");
  CHECK(std::distance(fs::directory_iterator(tmp.path), fs::directory_iterator()) == 1);

  const fs::path nowhere = tmp.path / "missing" / "plan.json";
  CHECK_THROWS_AS(savePlan(other, nowhere.string()), InputError);
  CHECK_FALSE(fs::exists(nowhere.parent_path()));
}

TEST_CASE("plan structural errors name the file and the field", "[plan_json]") {
  nlohmann::json good = planToJson(samplePlan());
  auto broken = [&](auto&& edit) {
    nlohmann::json j = good;
    edit(j);
    return parseError(j.dump());
  };
  CHECK(parseError(good.dump()) == "(no error)");
  CHECK(broken([](auto& j) {
          j["trips"][1]["path"][2] = {1.0, 2.0};
        }) == "plan.json: trips[1].path[2]: expected [x, y, t]");
  CHECK(broken([](auto& j) { j["trips"][0]["return"][0][2] = "soon"; }) ==
        "plan.json: trips[0].return[0]: expected [x, y, t]");
  CHECK(broken([](auto& j) { j["trips"][0].erase("lift"); }) == "plan.json: trips[0].lift: missing required field");
  CHECK(broken([](auto& j) { j["trips"][0]["robot"] = 1.5; }) ==
        "plan.json: trips[0].robot: expected an integer, got a fractional number");
  CHECK(broken([](auto& j) { j["trips"][0]["drop"] = {1.0}; }) ==
        "plan.json: trips[0].drop: expected an array of two numbers");
  CHECK(broken([](auto& j) { j["trips"][0]["grasp"] = "here"; }) ==
        "plan.json: trips[0].grasp: expected an array of two numbers");
  CHECK(broken([](auto& j) { j["trips"][0]["speed"] = 1; }) ==
        "plan.json: trips[0].speed: unknown field (known here: robot, object, exit, grasp, path, lift, "
        "return, drop)");
  CHECK(broken([](auto& j) { j["format"] = "mrcr-plan/2"; }) ==
        "plan.json: format: expected \"mrcr-plan/1\", got \"mrcr-plan/2\"");
  CHECK(broken([](auto& j) { j["status"] = "done"; }) == "plan.json: status: unknown plan status 'done'");
  CHECK(broken([](auto& j) { j.erase("makespan"); }) == "plan.json: makespan: missing required field");
  CHECK(broken([](auto& j) { j["trips"] = 3; }) == "plan.json: trips: expected an array, got number");
  CHECK(broken([](auto& j) { j["stats"] = 3; }) == "plan.json: stats: expected an object, got number");
  CHECK(broken([](auto& j) { j["robots"] = 1ULL << 40; }) == "plan.json: robots: integer out of range");
  CHECK(parseError("[1, 2]") == "plan.json: top level: expected an object, got array");
}

TEST_CASE("plan loading reports unreadable and malformed files", "[plan_json]") {
  test::TempDir tmp;
  const fs::path file = tmp.path / "bad.json";
  CHECK_THROWS_WITH(loadPlan(file.string()), Catch::Contains("bad.json: cannot open"));
  std::ofstream(file) << "{\n  \"format\": \"mrcr-plan/1\",\n  \"robots\": ,\n}";
  CHECK_THROWS_WITH(loadPlan(file.string()),
                    Catch::Contains("bad.json: line 3, column") && Catch::Contains("malformed JSON"));
}
