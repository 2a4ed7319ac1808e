// The mrcr-instance/1 loader (instances/io, MODEL.md "Instance" and "Instance file"): every bad
// input is rejected with one line that names the file and the field or object; valid files
// (several exits, static obstacles) load with their defaults and survive a save/load round trip
// unchanged.
#include <unistd.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <climits>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/model/InputError.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/TempFiles.hpp"

using namespace mrcr;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// A valid instance: MODEL.md's example with three objects (ids 3, 7, 9) and every field given.
nlohmann::json validInstance() {
  return nlohmann::json::parse(R"({
    "format": "mrcr-instance/1", "name": "io-test",
    "workspace": {"width": 10, "height": 8},
    "exits": [{"side": "south", "offset": 5.0, "width": 1.0, "capacity": 1}],
    "robot": {"radius": 0.3, "max_speed": 1.0, "pick_time": 5.0, "drop_time": 4.0, "reach": 0.1},
    "objects": [{"id": 3, "center": [4.2, 6.1], "size": [0.5, 0.2], "yaw": 0.7},
                {"id": 7, "center": [2.0, 2.0], "size": [1.0, 0.4], "yaw": 0.0},
                {"id": 9, "center": [8.0, 4.0], "size": [0.6, 0.3], "yaw": 1.2}]})");
}

std::string writeText(const test::TempDir& tmp, const std::string& text, const std::string& name = "inst.json") {
  return test::writeWhole(tmp.path / name, text);
}

// The message loadInstance raises for `text`; fails the test if it loads.
std::string loadError(const std::string& text) {
  test::TempDir tmp;
  const std::string path = writeText(tmp, text);
  try {
    loadInstance(path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    // One line, and it starts with the file's name.
    CHECK(what.find('\n') == std::string::npos);
    CHECK(what.rfind(path + ": ", 0) == 0);
    return what.substr(path.size() + 2);
  }
  FAIL("loaded without an error: " << text);
  return {};
}

std::string loadError(const nlohmann::json& j) { return loadError(j.dump(2)); }

}  // namespace

TEST_CASE("a valid instance file loads with its values and defaults", "[instance_io]") {
  test::TempDir tmp;
  const Instance full = loadInstance(writeText(tmp, validInstance().dump()));
  CHECK(full.name == "io-test");
  CHECK(full.width == 10);
  CHECK(full.height == 8);
  REQUIRE(full.size() == 3);
  CHECK(full.objects[1].id == 7);
  CHECK(full.objects[0].center == Vec2(4.2, 6.1));
  CHECK(full.objects[2].yaw == 1.2);
  CHECK(full.robot.drop_time == 4.0);
  CHECK(full.indexOfId(9) == 2);

  // MODEL.md defaults: pick and drop W / (2 v), reach 0.1, capacity max(1, floor(width / 2r)).
  nlohmann::json j = validInstance();
  j["robot"].erase("pick_time");
  j["robot"].erase("drop_time");
  j["robot"].erase("reach");
  j["robot"]["max_speed"] = 2.0;
  j["exits"][0].erase("capacity");
  j["exits"][0]["width"] = 1.3;
  const Instance defaults = loadInstance(writeText(tmp, j.dump()));
  CHECK(defaults.robot.pick_time == 2.5);
  CHECK(defaults.robot.drop_time == 2.5);
  CHECK(defaults.robot.reach == 0.1);
  CHECK(defaults.exits[0].capacity == 2);
}

TEST_CASE("save and load round-trip an instance bit for bit", "[instance_io]") {
  test::TempDir tmp;
  const Instance a = loadInstance(writeText(tmp, validInstance().dump()));
  const std::string path = (tmp.path / "saved.json").string();
  saveInstance(a, path);
  const Instance b = loadInstance(path);
  CHECK(formatInstance(a) == formatInstance(b));
  REQUIRE(b.size() == a.size());
  for (int i = 0; i < a.size(); ++i) {
    CHECK(b.objects[i].center == a.objects[i].center);
    CHECK(b.objects[i].yaw == a.objects[i].yaw);
  }
  // Nothing else is left in the directory (no temporary file of the atomic write).
  CHECK(std::distance(fs::directory_iterator(tmp.path), fs::directory_iterator()) == 2);
}

TEST_CASE("malformed JSON is reported with its line and column", "[instance_io]") {
  // A missing value: the comma on line 3, column 11.
  const std::string text = "{\n  \"format\": \"mrcr-instance/1\",\n  \"name\": ,\n}\n";
  const std::string e = loadError(text);
  CHECK_THAT(e, Contains("line 3, column 11"));
  CHECK_THAT(e, Contains("malformed JSON"));
  // A file cut off in the middle: the error is at its end (line 2).
  const std::string cut = validInstance().dump().substr(0, 40);
  CHECK_THAT(loadError("{\n" + cut.substr(1)), Contains("line 2"));
  // Not an object at all.
  CHECK_THAT(loadError(std::string("[1, 2]")), Contains("top level: expected an object"));
}

TEST_CASE("an unknown field is an error naming it", "[instance_io]") {
  nlohmann::json top = validInstance();
  top["colour"] = "red";
  CHECK_THAT(loadError(top), Contains("colour: unknown field"));
  nlohmann::json robot = validInstance();
  robot["robot"]["battery"] = 3;
  CHECK_THAT(loadError(robot), Contains("robot.battery: unknown field"));
  nlohmann::json object = validInstance();
  object["objects"][1]["mass"] = 2.0;
  CHECK_THAT(loadError(object), Contains("objects[1].mass: unknown field"));
  nlohmann::json exit = validInstance();
  exit["exits"][0]["door"] = true;
  CHECK_THAT(loadError(exit), Contains("exits[0].door: unknown field"));
}

TEST_CASE("a missing required field is an error naming it", "[instance_io]") {
  const std::vector<std::pair<nlohmann::json::json_pointer, std::string>> required = {
      {nlohmann::json::json_pointer("/format"), "format"},
      {nlohmann::json::json_pointer("/name"), "name"},
      {nlohmann::json::json_pointer("/workspace"), "workspace"},
      {nlohmann::json::json_pointer("/workspace/height"), "workspace.height"},
      {nlohmann::json::json_pointer("/exits"), "exits"},
      {nlohmann::json::json_pointer("/exits/0/side"), "exits[0].side"},
      {nlohmann::json::json_pointer("/exits/0/offset"), "exits[0].offset"},
      {nlohmann::json::json_pointer("/robot/radius"), "robot.radius"},
      {nlohmann::json::json_pointer("/robot/max_speed"), "robot.max_speed"},
      {nlohmann::json::json_pointer("/objects"), "objects"},
      {nlohmann::json::json_pointer("/objects/2/id"), "objects[2].id"},
      {nlohmann::json::json_pointer("/objects/0/center"), "objects[0].center"},
      {nlohmann::json::json_pointer("/objects/1/size"), "objects[1].size"},
      {nlohmann::json::json_pointer("/objects/1/yaw"), "objects[1].yaw"},
  };
  for (const auto& [pointer, field] : required) {
    nlohmann::json j = validInstance();
    j[pointer.parent_pointer()].erase(pointer.back());
    INFO(field);
    CHECK_THAT(loadError(j), Contains(field + ": missing required field"));
  }
}

TEST_CASE("wrong types and bad values are errors naming the field", "[instance_io]") {
  nlohmann::json format = validInstance();
  format["format"] = "mrcr-instance/2";
  CHECK_THAT(loadError(format), Contains("format: expected \"mrcr-instance/1\""));
  nlohmann::json type = validInstance();
  type["robot"]["radius"] = "0.3";
  CHECK_THAT(loadError(type), Contains("robot.radius: expected a number, got string"));
  nlohmann::json side = validInstance();
  side["exits"][0]["side"] = "up";
  CHECK_THAT(loadError(side), Contains("exits[0].side: expected one of south, north, west, east"));
  nlohmann::json id = validInstance();
  id["objects"][0]["id"] = 1.5;
  CHECK_THAT(loadError(id), Contains("objects[0].id: expected an integer"));
  nlohmann::json duplicate = validInstance();
  duplicate["objects"][2]["id"] = 3;
  CHECK_THAT(loadError(duplicate), Contains("objects[2] (id 3): duplicate id"));
  nlohmann::json capacity = validInstance();
  capacity["exits"][0]["capacity"] = 0;
  CHECK_THAT(loadError(capacity), Contains("exits[0].capacity: must be at least 1"));
}

TEST_CASE("non-positive sizes, speeds and times are errors naming the field", "[instance_io]") {
  const std::vector<std::pair<std::string, double>> fields = {
      {"/workspace/width", 0}, {"/workspace/height", -3},  {"/robot/radius", 0}, {"/robot/max_speed", -1},
      {"/robot/pick_time", 0}, {"/robot/drop_time", -0.5}, {"/robot/reach", 0},  {"/exits/0/width", 0},
  };
  for (const auto& [pointer, value] : fields) {
    nlohmann::json j = validInstance();
    j[nlohmann::json::json_pointer(pointer)] = value;
    std::string field = pointer.substr(1);
    std::replace(field.begin(), field.end(), '/', '.');
    if (field.rfind("exits.0", 0) == 0) field = "exits[0]" + field.substr(7);
    INFO(field);
    CHECK_THAT(loadError(j), Contains(field + ": must be positive"));
  }
  for (const nlohmann::json& size : {nlohmann::json{0.0, 0.2}, nlohmann::json{0.5, -0.2}}) {
    nlohmann::json j = validInstance();
    j["objects"][1]["size"] = size;
    CHECK_THAT(loadError(j), Contains("objects[1].size: length and width must be positive"));
  }
}

TEST_CASE("an object outside the workspace is an error naming the object", "[instance_io]") {
  nlohmann::json j = validInstance();
  j["objects"][2]["center"] = {9.8, 4.0};  // half its 0.6 length pokes through the east wall
  const std::string e = loadError(j);
  CHECK_THAT(e, Contains("objects[2] (id 9)"));
  CHECK_THAT(e, Contains("outside the workspace"));
  nlohmann::json rotated = validInstance();
  rotated["objects"][0]["center"] = {4.2, 7.9};  // a 0.7 rad yaw lifts a corner over y = 8
  CHECK_THAT(loadError(rotated), Contains("objects[0] (id 3): a corner lies outside the workspace"));
}

TEST_CASE("overlapping objects are an error naming both", "[instance_io]") {
  nlohmann::json j = validInstance();
  j["objects"][2]["center"] = {2.6, 2.1};  // into id 7 at (2, 2), 1.0 long
  CHECK_THAT(loadError(j), Contains("objects[2] (id 9): overlaps object id 7"));
  // Touching along an edge is not an overlap.
  nlohmann::json touching = validInstance();
  touching["objects"][2] = {{"id", 9}, {"center", {3.0, 2.0}}, {"size", {1.0, 0.4}}, {"yaw", 0.0}};
  test::TempDir tmp;
  CHECK(loadInstance(writeText(tmp, touching.dump())).size() == 3);
}

TEST_CASE("an exit narrower than a robot or off its wall is an error naming it", "[instance_io]") {
  nlohmann::json narrow = validInstance();
  narrow["exits"][0]["width"] = 0.5;  // 2 r = 0.6
  CHECK_THAT(loadError(narrow), Contains("exits[0].width: 0.5 is narrower than a robot"));
  nlohmann::json off = validInstance();
  off["exits"][0]["offset"] = 9.8;  // gap [9.3, 10.3] on a 10 m south wall
  CHECK_THAT(loadError(off), Contains("exits[0]: the gap [9.3, 10.3] is off the south wall"));
  nlohmann::json east = validInstance();
  east["exits"][0] = {{"side", "east"}, {"offset", 7.8}, {"width", 1.0}};  // east wall is 8 m long
  CHECK_THAT(loadError(east), Contains("is off the east wall [0, 8]"));
}

TEST_CASE("a missing file is an error naming it", "[instance_io]") {
  test::TempDir tmp;
  const std::string path = (tmp.path / "nowhere.json").string();
  CHECK_THROWS_WITH(loadInstance(path), Contains(path + ": cannot open"));
}

TEST_CASE("several exits load in file order with their own capacities", "[instance_io]") {
  nlohmann::json j = validInstance();
  j["exits"].push_back({{"side", "south"}, {"offset", 8.0}, {"width", 2.0}});  // touches no one
  j["exits"].push_back({{"side", "west"}, {"offset", 4.0}, {"width", 1.2}, {"capacity", 3}});
  j["exits"].push_back({{"side", "south"}, {"offset", 6.5}, {"width", 1.0}});  // [6, 7] meets [7, 9]
  test::TempDir tmp;
  const Instance in = loadInstance(writeText(tmp, j.dump()));
  REQUIRE(in.exitCount() == 4);
  CHECK(in.exits[1].capacity == 3);  // default floor(2.0 / 0.6)
  CHECK(in.exits[2].side == Side::West);
  CHECK(in.exits[2].capacity == 3);
  CHECK(in.startExit(5) == 1);
  CHECK(in.home(2) == Vec2(0.3, 4.0));
  CHECK(formatInstance(loadInstance(writeText(tmp, formatInstance(in), "again.json"))) == formatInstance(in));
}

TEST_CASE("two exits whose gaps overlap on one wall are an error naming both", "[instance_io]") {
  nlohmann::json j = validInstance();
  j["exits"].push_back({{"side", "south"}, {"offset", 5.8}, {"width", 1.0}});  // [5.3, 6.3]
  CHECK_THAT(loadError(j), Contains("exits[1]: the gap [5.3, 6.3] overlaps the gap [4.5, 5.5] of "
                                    "exits[0] on the south wall"));
}

TEST_CASE("two exits meeting at a corner are an error naming both", "[instance_io]") {
  nlohmann::json j = validInstance();
  j["exits"] = {{{"side", "east"}, {"offset", 0.5}, {"width", 1.0}},    // [0, 1] from (10, 0)
                {{"side", "south"}, {"offset", 9.6}, {"width", 0.8}}};  // [9.2, 10] to (10, 0)
  CHECK_THAT(loadError(j), Contains("exits[1]: the gap on the south wall meets the gap of exits[0] "
                                    "on the east wall at their common corner"));
  // The same two gaps at corners they do not share are fine.
  j["exits"][1]["offset"] = 0.4;  // [0, 0.8] on the south wall reaches (0, 0), not (10, 0)
  test::TempDir tmp;
  CHECK(loadInstance(writeText(tmp, j.dump())).exitCount() == 2);
}

TEST_CASE("a default capacity of a huge exit does not overflow", "[instance_io]") {
  nlohmann::json j = validInstance();
  j["workspace"]["width"] = 1e6;  // the largest length the loader takes (InstanceIO.cpp ranges)
  j["robot"]["radius"] = 1e-5;
  j["exits"][0] = {{"side", "south"}, {"offset", 5e5}, {"width", 1e6}};
  test::TempDir tmp;
  CHECK(loadInstance(writeText(tmp, j.dump())).exits[0].capacity == 1'000'000);  // 5e10 clamped
  j["workspace"]["width"] = 1e300;
  CHECK_THROWS_WITH(loadInstance(writeText(tmp, j.dump())), Contains("workspace.width: must be at most"));
}

namespace {

nlohmann::json withObstacles() {
  nlohmann::json j = validInstance();
  j["obstacles"] = nlohmann::json::parse(R"([{"center": [6.0, 2.0], "size": [1.0, 0.5], "yaw": 0.3},
                                             {"center": [5.0, 5.0], "size": [0.4, 2.0], "yaw": 0.0}])");
  return j;
}

}  // namespace

TEST_CASE("static obstacles load, round-trip and are written only when present", "[instance_io]") {
  test::TempDir tmp;
  const Instance in = loadInstance(writeText(tmp, withObstacles().dump()));
  REQUIRE(in.obstacles.size() == 2);
  CHECK(in.obstacles[1].id == 1);  // its index in the file
  CHECK(in.obstacles[0].center == Vec2(6.0, 2.0));
  CHECK(in.obstacles[0].yaw == 0.3);
  CHECK(in.obstacles[1].width == 2.0);
  const std::string text = formatInstance(in);
  CHECK_THAT(text, Contains("\"obstacles\": [\n    {\"center\":[6.0,2.0]"));
  CHECK(formatInstance(loadInstance(writeText(tmp, text, "again.json"))) == text);
  CHECK_THAT(formatInstance(loadInstance(writeText(tmp, validInstance().dump(), "none.json"))), !Contains("obstacles"));
}

TEST_CASE("bundled instance files round-trip byte for byte", "[instance_io]") {
  for (const char* name : {"instances/default.json", "instances/obstacles.json",
                           "instances/paper/cluttered-n10-s1.json", "instances/paper/scattered-n10-s1-wide.json"}) {
    const std::string path = std::string(MRCR_SOURCE_DIR) + "/" + name;
    std::ifstream file(path, std::ios::binary);
    REQUIRE(file);
    std::ostringstream text;
    text << file.rdbuf();
    INFO(name);
    CHECK(formatInstance(loadInstance(path)) == text.str());
  }
}

TEST_CASE("a bad obstacle is an error naming it", "[instance_io]") {
  nlohmann::json unknown = withObstacles();
  unknown["obstacles"][1]["id"] = 4;  // obstacles have no id
  CHECK_THAT(loadError(unknown), Contains("obstacles[1].id: unknown field"));
  nlohmann::json missing = withObstacles();
  missing["obstacles"][0].erase("yaw");
  CHECK_THAT(loadError(missing), Contains("obstacles[0].yaw: missing required field"));
  nlohmann::json size = withObstacles();
  size["obstacles"][0]["size"] = {1.0, 0.0};
  CHECK_THAT(loadError(size), Contains("obstacles[0].size: length and width must be positive"));
  nlohmann::json type = withObstacles();
  type["obstacles"] = {{"center", {1, 1}}};
  CHECK_THAT(loadError(type), Contains("obstacles: expected an array, got object"));
}

TEST_CASE("an obstacle outside the workspace is an error naming it", "[instance_io]") {
  nlohmann::json j = withObstacles();
  j["obstacles"][1]["center"] = {5.0, 7.5};  // 2 m tall, pokes through the north wall at 8
  CHECK_THAT(loadError(j), Contains("obstacles[1]: a corner lies outside the workspace"));
}

TEST_CASE("an obstacle overlapping an object is an error naming both", "[instance_io]") {
  nlohmann::json j = withObstacles();
  j["obstacles"][0]["center"] = {2.5, 2.2};  // onto id 7 at (2, 2)
  CHECK_THAT(loadError(j), Contains("obstacles[0]: overlaps object id 7"));
}

TEST_CASE("two overlapping obstacles are an error naming both", "[instance_io]") {
  nlohmann::json j = withObstacles();
  j["obstacles"][1]["center"] = {6.0, 2.5};  // onto obstacles[0]
  CHECK_THAT(loadError(j), Contains("obstacles[1]: overlaps obstacles[0]"));
}

TEST_CASE("an obstacle covering an exit's home is an error naming both", "[instance_io][obstacles]") {
  nlohmann::json j = withObstacles();
  // Home of exits[0] is (5, 0.3); a wall segment standing on the south wall 0.1 m east of it.
  j["obstacles"][0] = nlohmann::json::parse(R"({"center": [5.3, 0.5], "size": [0.2, 1.0], "yaw": 0.0})");
  CHECK_THAT(loadError(j), Contains("obstacles[0]: covers the home of exits[0]"));
  // Touching the robot's disc at home is allowed (clearance exactly r).
  j["obstacles"][0]["center"] = {5.4, 0.5};
  test::TempDir tmp;
  CHECK(loadInstance(writeText(tmp, j.dump())).obstacles.size() == 2);
}

TEST_CASE("an obstacle standing on a wall loads: wall segments touch it", "[instance_io][obstacles]") {
  nlohmann::json j = withObstacles();
  j["obstacles"][0] = nlohmann::json::parse(R"({"center": [9.0, 6.0], "size": [2.0, 0.15], "yaw": 0.0})");
  test::TempDir tmp;
  CHECK(loadInstance(writeText(tmp, j.dump())).obstacles[0].center == Vec2(9.0, 6.0));
}
