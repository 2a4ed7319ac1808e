// Sweep configs over room dimensions (docs/experiments.md "Config"): `size`, `obstacles` and
// `exit_count` of a family are grid axes, part of the run ids and instance stems where they are
// not the generator's defaults (so that older configs keep their ids and files), columns of every
// result line, and mistakes in them are one-line errors naming the file and the field.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "engine/model/InputError.hpp"
#include "experiments/RunGrid.hpp"
#include "experiments/SweepConfig.hpp"
#include "instances/io/JsonFile.hpp"

using namespace mrcr::runner;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

SweepConfig parseRoomsConfig(const json& j) {
  return parseSweepConfig(j, "rooms.json", ".", [](const std::string& name) { return name == "greedy"; });
}

json withFamily(const json& family) {
  return json{{"families", json::array({family})}, {"robots", {2}}, {"planners", {"greedy"}}};
}

std::string roomsConfigError(const json& family) {
  try {
    parseRoomsConfig(withFamily(family));
  } catch (const mrcr::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("room size and obstacles are grid axes with their own ids and instance files", "[sweep]") {
  const auto grid = expandGrid(parseRoomsConfig(withFamily(json::parse(
      R"({"kind": "scattered", "objects": [5], "seeds": [1, 2], "size": [10, 12.5], "obstacles": [0, 3]})"))));
  REQUIRE(grid.size() == std::size_t{2} * 2 * 2);
  std::set<std::string> ids, stems;
  for (const RunSpec& run : grid) {
    ids.insert(run.id);
    stems.insert(instanceStem(run));
  }
  CHECK(ids.size() == grid.size());
  CHECK(stems.size() == grid.size());
  CHECK(stems.count("scattered-n5-s1") == 1);
  CHECK(stems.count("scattered-n5-s2-w12.5") == 1);
  CHECK(stems.count("scattered-n5-s1-m3") == 1);
  CHECK(stems.count("scattered-n5-s2-w12.5-m3") == 1);
  // Size is the outermost axis of a family, then obstacles.
  CHECK(grid.front().size == 10);
  CHECK(grid.back().size == 12.5);
  CHECK(grid.back().obstacles == 3);
}

TEST_CASE("default room dimensions leave run ids and instance stems as they were", "[sweep]") {
  const json plain = json::parse(R"({"kind": "cluttered", "objects": [6], "seeds": [4]})");
  json explicitDefaults = plain;
  explicitDefaults["size"] = 10;
  explicitDefaults["obstacles"] = json::array({0});
  explicitDefaults["exit_count"] = 1;
  const auto a = expandGrid(parseRoomsConfig(withFamily(plain)));
  const auto b = expandGrid(parseRoomsConfig(withFamily(explicitDefaults)));
  REQUIRE(a.size() == 1);
  REQUIRE(b.size() == 1);
  CHECK(a[0].id == b[0].id);
  CHECK(instanceStem(a[0]) == "cluttered-n6-s4");
  const json params = runParameters(a[0]);
  CHECK_FALSE(params.contains("size"));
  CHECK_FALSE(params.contains("obstacles"));
  // ... but every result line names them.
  const json columns = runColumns(a[0]);
  CHECK(columns["size"] == 10);
  CHECK(columns["obstacles"] == 0);
  CHECK(columns["exit_count"] == 1);
  CHECK(columns["kind"] == "cluttered");
}

TEST_CASE("a room with obstacles is a different run than the same room without", "[sweep]") {
  const auto grid = expandGrid(parseRoomsConfig(
      withFamily(json::parse(R"({"kind": "cluttered", "objects": [6], "seeds": [4], "obstacles": 2, "size": 14})"))));
  REQUIRE(grid.size() == 1);
  CHECK(runParameters(grid[0])["obstacles"] == 2);
  CHECK(runParameters(grid[0])["size"] == 14);
  CHECK(instanceStem(grid[0]) == "cluttered-n6-s4-w14-m2");
}

TEST_CASE("room dimension mistakes are one line naming the file and field", "[sweep]") {
  const json base = json::parse(R"({"kind": "scattered", "objects": [5], "seeds": [1]})");
  auto with = [&](const char* key, const json& value) {
    json family = base;
    family[key] = value;
    return roomsConfigError(family);
  };
  CHECK(with("size", 3) == "rooms.json: families[0].size: expected a room side in [4, 1000] m, got 3");
  CHECK(with("size", json::array({12, 12})) == "rooms.json: families[0].size[1]: listed twice");
  CHECK(with("size", "big").rfind("rooms.json: families[0].size: ", 0) == 0);
  CHECK(with("size", 2000).rfind("rooms.json: families[0].size: ", 0) == 0);
  CHECK(with("obstacles", -1).rfind("rooms.json: families[0].obstacles: ", 0) == 0);
  CHECK(with("obstacles", json::array({1, "two"})).rfind("rooms.json: families[0].obstacles[1]: ", 0) == 0);
  CHECK(with("exit_count", 0).rfind("rooms.json: families[0].exit_count: ", 0) == 0);
  CHECK(with("exit_count", json::array({1, 9})).rfind("rooms.json: families[0].exit_count[1]: ", 0) == 0);
  // `exit` stays the width; a misspelt count is an unknown field, not a silent default.
  CHECK(with("exits", 2).rfind("rooms.json: families[0].exits: unknown field", 0) == 0);
  for (const std::string& message : {with("size", 3), with("exit_count", 9), with("exits", 2)})
    CHECK(message.find('\n') == std::string::npos);
}

TEST_CASE("the scaling configs expand, 1 to 4 exits", "[sweep]") {
  const std::map<std::string, std::pair<std::size_t, std::size_t>> runs = {
      // (runs, runs with one exit only)
      {"scaling", {(3 * 2 * 4 + 2 * 2 * 4 + 2 * 2 * 4 + 1) * 4, (3 * 2 + 2 * 2 + 2 * 2 + 1) * 4}},
      {"scaling-cluster", {7 * 10 * 3 * 4 * 6 * 3, 7 * 10 * 3 * 6 * 3}}};
  for (const auto& [name, count] : runs) {
    INFO(name);
    const std::string path = std::string(MRCR_SOURCE_DIR) + "/experiments/paper/" + name + ".json";
    const fs::path base = fs::path(path).parent_path();
    json document = mrcr::loadJsonFile(path);
    std::size_t exit_counts = 1;
    for (const json& family : document["families"]) {
      if (family.contains("exit_count")) exit_counts = std::max(exit_counts, family["exit_count"].size());
    }
    CHECK(exit_counts == 4);  // 1 to 4 exits
    CHECK(expandGrid(parseSweepConfig(document, path, base, nullptr)).size() == count.first);
    for (json& family : document["families"]) family.erase("exit_count");
    const SweepConfig one_exit = parseSweepConfig(document, path, base, nullptr);
    CHECK(one_exit.name == name);
    CHECK(expandGrid(one_exit).size() == count.second);
  }
}
