// `mrcr view` and `mrcr render --time` on the command line: the page is one self-contained file
// holding every plan; plans of another instance, or that do not fit it, are refused with one
// line and exit 2, nothing written (COMMON rules; MODEL.md "Plan file"). The page's drawing is
// tested in a real browser by tests/browser/test_view.py.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/RunCli.hpp"

using namespace mrcr;
using test::runCli;

namespace {

struct Solved {
  test::TempDir dir;
  std::string instance = dir / "room.json", plan = dir / "plan.json";
  Solved() {
    saveInstance(generateInstance({LayoutKind::Scattered, 6, 4, ExitWidth::Narrow}).instance, instance);
    REQUIRE(runCli({"solve", instance, "--robots", "2", "--planner", "greedy", "-o", plan}).exit_code == 0);
  }
  // A copy of the plan with one change, written beside it.
  std::string tampered(const std::string& name, const std::function<void(nlohmann::json&)>& change) const {
    nlohmann::json j = nlohmann::json::parse(test::readWhole(plan));
    change(j);
    std::string path = dir / name;  // not const: returned by move
    std::ofstream(path) << j.dump();
    return path;
  }
};

}  // namespace

TEST_CASE("view writes one self-contained page holding every plan", "[view][cli]") {
  Solved s;
  const std::string page = s.dir / "view.html";
  const auto r = runCli({"view", s.instance, s.plan, s.plan, "-o", page});
  REQUIRE(r.exit_code == 0);
  const std::string html = test::readWhole(page);
  CHECK_THAT(html, Catch::StartsWith("<!DOCTYPE html>"));
  // nothing fetched: no external script, style or image
  CHECK_THAT(html, !Catch::Contains("src=") && !Catch::Contains("href=") && !Catch::Contains("http"));
  CHECK_THAT(html, Catch::Contains("const Timeline") && Catch::Contains("const Gantt"));
  const auto start = html.find("id=\"mrcr-data\">") + 15;
  const nlohmann::json data = nlohmann::json::parse(html.substr(start, html.find("</script>", start) - start));
  CHECK(data["plans"].size() == 2);
  CHECK(data["plans"][0]["planner"] == "greedy");
  CHECK(data["instance"]["objects"].size() == 6);
}

TEST_CASE("view and render --time refuse plans that are not of the instance", "[view][cli]") {
  Solved s;
  const std::string page = s.dir / "view.html", svg = s.dir / "snap.svg";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {s.tampered("other.json", [](nlohmann::json& j) { j["instance"] = "another-room"; }), "another-room"},
      {s.tampered("object.json", [](nlohmann::json& j) { j["trips"][0]["object"] = 999; }), "object 999"},
      {s.tampered("robot.json", [](nlohmann::json& j) { j["trips"][0]["robot"] = 5; }), "robot 5"},
      {s.tampered("exit.json", [](nlohmann::json& j) { j["trips"][0]["exit"] = 3; }), "exit 3"},
  };
  for (const auto& [plan, says] : bad) {
    const auto r = runCli({"view", s.instance, s.plan, plan, "-o", page});
    CHECK(r.exit_code == 2);
    CHECK(test::lineCount(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains(says));
    CHECK(!std::filesystem::exists(page));
  }
  // render checks ids and indices (not the name: a renamed instance file still draws)
  for (std::size_t i = 1; i < bad.size(); ++i) {
    const auto r = runCli({"render", s.instance, bad[i].first, "--time", "3", "-o", svg});
    CHECK(r.exit_code == 2);
    CHECK(test::lineCount(r.err) == 1);
    CHECK(!std::filesystem::exists(svg));
  }
  CHECK(runCli({"render", s.instance, s.plan, "--time", "-1", "-o", svg}).exit_code == 2);
  CHECK(runCli({"render", s.instance, "--time", "3", "-o", svg}).exit_code == 2);
  CHECK(!std::filesystem::exists(svg));
}

TEST_CASE("render --time draws robots where the plan has them and only present objects", "[view][cli]") {
  Solved s;
  const nlohmann::json plan = nlohmann::json::parse(test::readWhole(s.plan));
  const nlohmann::json& trip = plan["trips"][0];
  // the middle of the first trip's approach: robot inside, its object still present
  const auto& a = trip["path"].front();
  const auto& b = trip["path"].back();
  const double t = (a[2].get<double>() + b[2].get<double>()) / 2;
  const std::string svg = s.dir / "snap.svg";
  REQUIRE(runCli({"render", s.instance, s.plan, "--time", std::to_string(t), "-o", svg}).exit_code == 0);
  const std::string text = test::readWhole(svg);
  CHECK_THAT(text, Catch::Contains("<title>robot " + std::to_string(trip["robot"].get<int>()) + ", travelling out"));
  // after the makespan every object is gone and everybody is idle outside
  REQUIRE(
      runCli({"render", s.instance, s.plan, "--time", std::to_string(plan["makespan"].get<double>() + 1), "-o", svg})
          .exit_code == 0);
  const std::string after = test::readWhole(svg);
  CHECK_THAT(after, !Catch::Contains("<polygon") && Catch::Contains("r0 idle") && Catch::Contains("r1 idle"));
}
