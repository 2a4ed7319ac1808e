// The `mrcr` command as a user runs it (the built binary, MRCR_CLI):
// bad input exits with code 2, one line on stderr and no output file; `generate` writes the same
// bytes for the same seed and prints the unreachable share; `inspect --json` prints the issue's
// format with the file's ids.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/motion/MotionOracle.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/Rooms.hpp"
#include "tests/support/RunCli.hpp"

using namespace mrcr;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

std::string write(const test::TempDir& tmp, const std::string& name, const std::string& text) {
  return test::writeWhole(tmp.path / name, text);
}

const char* kValid = R"({"format": "mrcr-instance/1", "name": "cli",
  "workspace": {"width": 10, "height": 10},
  "exits": [{"side": "south", "offset": 5.0, "width": 1.0}],
  "robot": {"radius": 0.3, "max_speed": 1.0},
  "objects": [{"id": 4, "center": [4.2, 6.1], "size": [0.5, 0.2], "yaw": 0.7},
              {"id": 8, "center": [2.0, 2.0], "size": [1.0, 0.4], "yaw": 0.0}]})";

// One bad file per kind of error of the loader, with a word its message must contain.
std::vector<std::pair<std::string, std::string>> badFiles() {
  const auto edit = [](const std::string& pointer, const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(kValid);
    j[nlohmann::json::json_pointer(pointer)] = value;
    return j.dump();
  };
  nlohmann::json unknown = nlohmann::json::parse(kValid);
  unknown["objects"][0]["colour"] = "red";
  nlohmann::json missing = nlohmann::json::parse(kValid);
  missing["robot"].erase("radius");
  return {
      // The position is where parsing stopped: the end of the offending token "x".
      {"{\"format\": \"mrcr-instance/1\",\n \"name\" \"x\"}", "line 2, column 11"},
      {unknown.dump(), "objects[0].colour: unknown field"},
      {missing.dump(), "robot.radius: missing required field"},
      {edit("/objects/1/size", {0.0, 0.4}), "objects[1].size"},
      {edit("/robot/max_speed", -1.0), "robot.max_speed: must be positive"},
      {edit("/robot/pick_time", 0.0), "robot.pick_time: must be positive"},
      {edit("/objects/1/center", {0.3, 2.0}), "objects[1] (id 8): a corner lies outside the workspace"},
      {edit("/objects/1/center", {4.0, 6.0}), "objects[1] (id 8): overlaps object id 4"},
      {edit("/exits/0/width", 0.4), "exits[0].width"},
      {edit("/exits/0/offset", 0.2), "off the south wall"},
  };
}

}  // namespace

TEST_CASE("every bad instance gives exit code 2, one line naming file and field, no output", "[cli]") {
  test::TempDir tmp;
  for (const auto& [text, expected] : badFiles()) {
    const std::string file = write(tmp, "bad.json", text);
    INFO(expected);
    for (const std::string command : {"inspect", "render"}) {
      const fs::path output = tmp.path / "picture.svg";
      const auto r = command == "render" ? test::runCli({command, file, "-o", output.string()})
                                         : test::runCli({command, file, "--json"});
      INFO(command << ": " << r.err);
      CHECK(r.exit_code == 2);
      CHECK(test::lineCount(r.err) == 1);
      CHECK_THAT(r.err, Contains(file + ": "));
      CHECK_THAT(r.err, Contains(expected));
      CHECK_FALSE(fs::exists(output));
    }
  }
}

TEST_CASE("bad options give exit code 2 and one line, and generate writes nothing", "[cli]") {
  test::TempDir tmp;
  const fs::path output = tmp.path / "gen.json";
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"--kind", "cluttered", "--objects", "0"},
                                             {"--kind", "heaps", "--objects", "5"},
                                             {"--objects", "5", "--exit", "huge"},
                                             {"--objects", "many"}}) {
    std::vector<std::string> command{"generate"};
    command.insert(command.end(), args.begin(), args.end());
    command.insert(command.end(), {"-o", output.string()});
    const auto r = test::runCli(command);
    INFO(args.back() << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(test::lineCount(r.err) == 1);
    CHECK_FALSE(fs::exists(output));
  }
  // A directory that does not exist: the write fails cleanly.
  const auto r = test::runCli({"generate", "--objects", "5", "-o", (tmp.path / "no" / "gen.json").string()});
  CHECK(r.exit_code == 2);
  CHECK(test::lineCount(r.err) == 1);
  CHECK_THAT(r.err, Contains("gen.json"));
}

TEST_CASE("generate is deterministic and prints the unreachable share", "[cli]") {
  test::TempDir tmp;
  const fs::path a = tmp.path / "a.json", b = tmp.path / "b.json";
  const auto first =
      test::runCli({"generate", "--kind", "cluttered", "--objects", "12", "--seed", "5", "-o", a.string()});
  const auto second =
      test::runCli({"generate", "--kind", "cluttered", "--objects", "12", "--seed", "5", "-o", b.string()});
  REQUIRE(first.exit_code == 0);
  REQUIRE(second.exit_code == 0);
  CHECK(test::readWhole(a) == test::readWhole(b));
  CHECK_THAT(first.out, Contains("unreachable at the start ("));
  CHECK_THAT(first.out, Contains("%)"));
  // A different seed gives a different room; the file loads.
  const auto other =
      test::runCli({"generate", "--kind", "cluttered", "--objects", "12", "--seed", "6", "-o", b.string()});
  REQUIRE(other.exit_code == 0);
  CHECK(test::readWhole(a) != test::readWhole(b));
  CHECK(loadInstance(b.string()).size() == 12);
}

TEST_CASE("inspect --json prints reachability, distance and blockers with the file's ids", "[cli]") {
  test::TempDir tmp;
  Instance pocket = test::pocketRoom();
  for (Object& o : pocket.objects) o.id = 10 + o.id;  // file ids differ from indices
  const std::string file = (tmp.path / "pocket.json").string();
  saveInstance(pocket, file);
  const auto r = test::runCli({"inspect", file, "--json"});
  REQUIRE(r.exit_code == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  CHECK(r.out.rfind("{\"objects\": [{\"id\": 10, \"reachable\": ", 0) == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j.size() == 1);
  REQUIRE(j["objects"].size() == 5);
  const MotionOracle oracle(pocket);
  const ObjectSet all = ObjectSet::firstN(pocket.size());
  for (int o = 0; o < pocket.size(); ++o) {
    const nlohmann::json& x = j["objects"][o];
    CHECK(x.size() == 4);
    CHECK(x["id"] == 10 + o);
    const MotionResult m = oracle.compute(o, all);
    CHECK(x["reachable"] == m.reachable);
    if (m.reachable) {
      CHECK(x["distance"].get<double>() == m.length);
      CHECK(x["blocked_by"].empty());
      continue;
    }
    CHECK(x["distance"].is_null());
    // blocked_by is minimal: without it o is reachable, and each member alone puts it back.
    ObjectSet blockers;
    for (const auto& id : x["blocked_by"]) blockers.set(pocket.indexOfId(id.get<int>()));
    REQUIRE_FALSE(blockers.empty());
    CHECK(oracle.compute(o, all - blockers).reachable);
    blockers.forEach([&](int b) { CHECK_FALSE(oracle.compute(o, (all - blockers).with(b)).reachable); });
  }
  CHECK(j["objects"][3]["reachable"] == false);  // the prize in the pocket

  const auto table = test::runCli({"inspect", file});
  REQUIRE(table.exit_code == 0);
  CHECK_THAT(table.out, Contains("1 unreachable"));
  CHECK_THAT(table.out, Contains("id  13  unreachable  blocked by ids "));
}
