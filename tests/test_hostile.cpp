// Hostile input against the `mrcr` binary (COMMON rule: bad input never crashes and never loses
// data): one case per class of attack and per input kind (instance, plan, sweep config, results
// file, command-line option, output path). Each asserts exit code 2 (bad input), exactly one
// stderr line naming the file or option and the cause, and that no output or temporary file is
// left behind; output targets that are not regular files must still be what they were.
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "instances/io/AtomicFile.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/RunCli.hpp"
#include "tests/support/SweepHarness.hpp"
#include "tests/support/TestInstances.hpp"

using namespace mrcr;
using Catch::Matchers::Contains;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json randomValidInstance() {
  Instance in = test::randomCluttered(4, 7);
  return instanceToJson(in);
}

std::string deepArray(int levels) { return std::string(levels, '[') + std::string(levels, ']'); }

// Exit code 2, one line "mrcr: error: ..." containing every needle.
void expectRefused(const test::CliResult& r, std::initializer_list<std::string> needles) {
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK(test::lineCount(r.err) == 1);
  CHECK(r.err.rfind("mrcr: error: ", 0) == 0);
  CHECK(r.err.size() < 600);
  for (const std::string& n : needles) CHECK_THAT(r.err, Contains(n));
}

// The files in `dir` besides `inputs`: none may be left (no output, no temporary).
std::vector<std::string> leftovers(const fs::path& dir, std::initializer_list<std::string> inputs) {
  std::vector<std::string> extra;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(inputs.begin(), inputs.end(), name) == inputs.end()) extra.push_back(name);
  }
  return extra;
}

}  // namespace

TEST_CASE("hostile instance files are refused with one line naming file and field", "[hostile]") {
  test::TempDir dir;
  const std::string in = dir / "in.json", out = dir / "plan.json";
  auto solve = [&] { return test::runCli({"solve", in, "--robots", "2", "-o", out}); };

  SECTION("nesting 100 000 levels deep (the parser must not recurse into it)") {
    test::writeWhole(in, deepArray(100000));
    expectRefused(solve(), {in, "nested deeper than"});
  }
  SECTION("a duplicate key") {
    json j = randomValidInstance();
    std::string text = j.dump();
    text.insert(text.find("\"radius\""), "\"radius\": 0.3, ");
    test::writeWhole(in, text);
    expectRefused(solve(), {in, "robot", "duplicate key \"radius\""});
  }
  SECTION("a number that overflows a double") {
    std::string text = randomValidInstance().dump();
    const auto at = text.find("\"max_speed\":") + 12;
    text.replace(at, text.find_first_of(",}", at) - at, "1e309");
    test::writeWhole(in, text);
    expectRefused(solve(), {in, "line 1", "robot.max_speed: number out of range", "1e309"});
  }
  SECTION("a finite time that would make every makespan infinite") {
    json j = randomValidInstance();
    j["robot"]["pick_time"] = 1e308;
    test::writeWhole(in, j.dump());
    expectRefused(solve(), {in, "robot.pick_time", "must be at most"});
  }
  SECTION("a directory given as the instance") {
    fs::create_directory(in);
    expectRefused(solve(), {in, "is a directory"});
  }
  SECTION("a newline in a value cannot forge a second error line") {
    json j = randomValidInstance();
    j["exits"][0]["side"] = "up\nmrcr: error: forged";
    test::writeWhole(in, j.dump());
    const auto r = solve();
    expectRefused(r, {in, "exits[0].side", "\\n"});
  }
  SECTION("a 50 MB string is not echoed back") {
    json j = randomValidInstance();
    j["format"] = std::string(50'000'000, 'x');  // NOLINT(bugprone-string-constructor): the size is the test
    test::writeWhole(in, j.dump());
    expectRefused(solve(), {in, "format", "longer than"});
  }
  fs::remove_all(in);
  CHECK(leftovers(dir.path, {}).empty());
}

TEST_CASE("a tiny radius with the default exit capacity loads, plans and validates", "[hostile]") {
  test::TempDir dir;
  json j = randomValidInstance();
  // The default capacity width / 2r is 2.5e10 robots at once: clamped, not overflowed into an int.
  j["workspace"] = {{"width", 1e6}, {"height", 1e6}};
  j["robot"]["radius"] = 2e-6;
  j["robot"]["pick_time"] = j["robot"]["drop_time"] = 1.0;
  j["exits"][0] = {{"side", "south"}, {"offset", 5e5}, {"width", 1e5}};
  j["objects"] = json::array();
  test::writeWhole(dir / "in.json", j.dump());
  const auto solved = test::runCli({"solve", dir / "in.json", "-o", dir / "plan.json"});
  INFO(solved.err);
  REQUIRE(solved.exit_code == 0);
  CHECK(test::runCli({"validate", dir / "in.json", dir / "plan.json"}).exit_code == 0);
}

TEST_CASE("hostile plan files are refused by the validator with one line", "[hostile]") {
  test::TempDir dir;
  test::writeWhole(dir / "in.json", randomValidInstance().dump());
  REQUIRE(test::runCli({"solve", dir / "in.json", "-o", dir / "plan.json"}).exit_code == 0);
  const json plan = json::parse(test::readWhole(dir / "plan.json"));

  SECTION("deep nesting") {
    test::writeWhole(dir / "bad.json", deepArray(100000));
    expectRefused(test::runCli({"validate", dir / "in.json", dir / "bad.json"}), {dir / "bad.json", "nested deeper"});
  }
  SECTION("a duplicate key") {
    std::string text = plan.dump();
    text.insert(1, "\"makespan\": 1, ");
    test::writeWhole(dir / "bad.json", text);
    expectRefused(test::runCli({"validate", dir / "in.json", dir / "bad.json"}),
                  {dir / "bad.json", "duplicate key \"makespan\""});
  }
  SECTION("a number that overflows") {
    std::string text = plan.dump();
    const auto at = text.find("\"makespan\":") + 11;
    text.replace(at, text.find_first_of(",}", at) - at, "-1e400");
    test::writeWhole(dir / "bad.json", text);
    expectRefused(test::runCli({"validate", dir / "in.json", dir / "bad.json"}), {dir / "bad.json", "out of range"});
  }
}

TEST_CASE("a plan that breaks a rule thousands of times gets a bounded report", "[hostile]") {
  test::TempDir dir;
  test::writeWhole(dir / "in.json", randomValidInstance().dump());
  REQUIRE(test::runCli({"solve", dir / "in.json", "-o", dir / "plan.json"}).exit_code == 0);
  json plan = json::parse(test::readWhole(dir / "plan.json"));
  const json trip = plan["trips"][0];
  for (int i = 0; i < 3000; ++i) plan["trips"].push_back(trip);
  test::writeWhole(dir / "bad.json", plan.dump());
  const test::CliResult r = test::runCli({"validate", dir / "in.json", dir / "bad.json"});
  CHECK(r.exit_code == 1);
  CHECK(test::lineCount(r.out) <= 101);
  CHECK_THAT(r.out, Contains("the first 100 shown"));
}

TEST_CASE("output paths that are not regular files are never replaced", "[hostile]") {
  test::TempDir dir;
  const std::string in = dir / "in.json";
  test::writeWhole(in, randomValidInstance().dump());
  auto solveTo = [&](const std::string& out) { return test::runCli({"solve", in, "-o", out}); };

  SECTION("a character device is written through") {
    const auto r = solveTo("/dev/null");
    CHECK(r.exit_code == 0);
    struct stat st {};
    REQUIRE(::stat("/dev/null", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
  }
  SECTION("a FIFO is refused") {
    REQUIRE(::mkfifo((dir / "fifo").c_str(), 0644) == 0);
    expectRefused(solveTo(dir / "fifo"), {dir / "fifo", "FIFO", "refusing"});
    CHECK(fs::is_fifo(dir / "fifo"));
    CHECK(leftovers(dir.path, {"in.json", "fifo"}).empty());
  }
  SECTION("a directory is refused") {
    fs::create_directory(dir / "d");
    expectRefused(solveTo(dir / "d"), {dir / "d", "directory"});
    CHECK(fs::is_directory(dir / "d"));
    CHECK(leftovers(dir.path, {"in.json", "d"}).empty());
  }
  SECTION("a symlink is followed: the target is replaced, the link and permissions stay") {
    test::writeWhole(dir / "target.json", "old");
    fs::permissions(dir / "target.json", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    fs::create_symlink("target.json", dir / "link.json");
    REQUIRE(solveTo(dir / "link.json").exit_code == 0);
    CHECK(fs::is_symlink(dir / "link.json"));
    CHECK(test::readWhole(dir / "target.json").find("mrcr-plan/1") != std::string::npos);
    CHECK((fs::status(dir / "target.json").permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    CHECK(leftovers(dir.path, {"in.json", "target.json", "link.json"}).empty());
  }
  SECTION("a missing folder: the reason is named") {
    expectRefused(solveTo(dir / "no/such/plan.json"), {"plan.json", "No such file or directory"});
  }
}

TEST_CASE("a writer killed mid-write leaves a temporary that the next write removes", "[hostile]") {
  test::TempDir dir;
  const std::string target = dir / "out.json";
  const pid_t child = ::fork();
  if (child == 0) {
    const struct rlimit small { 16, 16 };
    ::setrlimit(RLIMIT_FSIZE, &small);  // the write past 16 bytes ends the process (SIGXFSZ)
    writeFileAtomically(target, std::string(1 << 20, 'x'));
    std::_Exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(leftovers(dir.path, {}).size() == 1);  // the dead writer's temporary
  CHECK_FALSE(fs::exists(target));
  writeFileAtomically(target, "new\n");
  CHECK(leftovers(dir.path, {"out.json"}).empty());
  CHECK(test::readWhole(target) == "new\n");
}

TEST_CASE("hostile command-line numbers are refused naming the option", "[hostile]") {
  test::TempDir dir;
  test::writeWhole(dir / "in.json", randomValidInstance().dump());
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--t1", "12abc"}, "--t1"},
      {{"--t1", "-5"}, "--t1"},
      {{"--memory-limit", "nan"}, "--memory-limit"},
      {{"--time-limit", "inf"}, "--time-limit"},
      {{"--time-limit", "-1"}, "--time-limit"},
      {{"--robots", "99999999999999999999"}, "--robots"},
      {{"--robots", "65"}, "--robots"},
      {{"--threads", "0"}, "--threads"},
      {{"--seed", "-1"}, "--seed"},
      {{"--robots", "2x"}, "--robots"},
  };
  for (const auto& [extra, option] : cases) {
    std::vector<std::string> args = {"solve", dir / "in.json", "-o", dir / "plan.json"};
    args.insert(args.end(), extra.begin(), extra.end());
    expectRefused(test::runCli(args), {option});
  }
  expectRefused(test::runCli({"solve", dir / "in.json", "-o", dir / "plan.json", "--planner", "astar", "--option",
                              "incumbent=bogus"}),
                {"--option incumbent", "bogus"});
  CHECK(leftovers(dir.path, {"in.json"}).empty());
}

TEST_CASE("astar stopped by its memory budget says out_of_memory", "[hostile]") {
  test::TempDir dir;
  test::writeWhole(dir / "in.json", instanceToJson(test::randomCluttered(10, 4)).dump());
  const auto r =
      test::runCli({"solve", dir / "in.json", "--planner", "astar", "--memory-limit", "0.01", "-o", dir / "plan.json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json plan = json::parse(test::readWhole(dir / "plan.json"));
  CHECK(plan["status"] == "out_of_memory");
  CHECK(plan["stats"]["stopped_by"] == "memory");
}

TEST_CASE("an object over the exit's home is named as the cause", "[hostile]") {
  test::TempDir dir;
  Instance in = test::emptyInstance();
  test::addObject(in, in.home() + Vec2(0, 0.3), 0.6, 0.4);
  test::writeWhole(dir / "in.json", instanceToJson(in).dump());
  const auto r = test::runCli({"solve", dir / "in.json", "-o", dir / "plan.json"});
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Contains("covers the home of exits[0]"));
  CHECK(test::lineCount(r.err) == 1);
}

TEST_CASE("hostile sweep configs are refused before anything is created", "[hostile]") {
  test::SweepHarness h("hostile-sweep");
  const json base = json::parse(R"({
    "families": [{"kind": "cluttered", "objects": [3], "seeds": [1]}],
    "robots": [2], "planners": ["greedy"], "time_limit_s": 20
  })");
  auto refused = [&](const std::string& config, std::initializer_list<std::string> needles) {
    const auto r = h.mrcr({"sweep", config, "-o", "out"});
    test::CliResult c{r.exit_code, r.out, r.err};
    expectRefused(c, needles);
    CHECK_FALSE(fs::exists(h.dir() / "out"));
  };
  SECTION("robots beyond what solve takes") {
    json j = base;
    j["robots"] = {2, 65};
    h.writeJson("c.json", j);
    refused("c.json", {"c.json", "robots[1]", "[1, 64]"});
  }
  SECTION("a planner option the planner refuses") {
    json j = base;
    j["planners"] = json::parse(R"([{"name": "astar", "options": {"incumbent": "bogus"}}])");
    h.writeJson("c.json", j);
    refused("c.json", {"c.json", "planners[0].options", "bogus"});
  }
  SECTION("a name that leaves the output folder") {
    json j = base;
    j["name"] = "../../x";
    h.writeJson("c.json", j);
    const auto r = h.mrcr({"sweep", "c.json"});
    expectRefused({r.exit_code, r.out, r.err}, {"c.json", "name"});
    CHECK_FALSE(fs::exists(h.dir() / "results"));
    CHECK_FALSE(fs::exists(h.dir().parent_path().parent_path() / "x"));
  }
  SECTION("instances that cannot be generated leave no output folder") {
    json j = base;
    j["families"][0]["objects"] = {256};  // no feasible layout fits a 10 m room
    h.writeJson("c.json", j);
    refused("c.json", {"generating cluttered-n256-s1", "no feasible layout"});
  }
  SECTION("deep nesting and duplicate keys") {
    h.write("deep.json", deepArray(100000));
    refused("deep.json", {"deep.json", "nested deeper"});
    h.write("dup.json", R"({"robots": [2], "robots": [3]})");
    refused("dup.json", {"dup.json", "duplicate key \"robots\""});
  }
}

TEST_CASE("a hostile sidecar stops the sweep and leaves no results file", "[hostile]") {
  test::SweepHarness h("hostile-sidecar");
  h.writeJson("c.json", json::parse(R"({
    "families": [{"kind": "cluttered", "objects": [3], "seeds": [1]}], "robots": [1], "planners": ["greedy"]
  })"));
  fs::create_directories(h.dir() / "out");
  for (const std::string& text : {deepArray(100000), std::string(R"({"sweep": "a", "sweep": "b"})")}) {
    h.write("out/results.sweep.json", text);
    const auto r = h.mrcr({"sweep", "c.json", "-o", "out"});
    expectRefused({r.exit_code, r.out, r.err}, {"results.sweep.json"});
    CHECK_FALSE(fs::exists(h.dir() / "out/results.jsonl"));
  }
}

TEST_CASE("hostile results files are refused naming file and line", "[hostile]") {
  test::SweepHarness h("hostile-results");
  const std::string good = R"({"sweep": "s", "run": "r1", "status": "solved"})";
  h.write("deep.jsonl", good + "\n" + deepArray(100000) + "\n" + good + "\n");
  auto r = h.mrcr({"report", "deep.jsonl"});
  expectRefused({r.exit_code, r.out, r.err}, {"deep.jsonl:2", "nested deeper"});
  h.write("dup.jsonl", R"({"sweep": "s", "run": "r1", "run": "r2"})"
                       "\n" +
                           good + "\n");
  r = h.mrcr({"report", "dup.jsonl"});
  expectRefused({r.exit_code, r.out, r.err}, {"dup.jsonl:1", "duplicate key \"run\""});
  r = h.mrcr({"merge", "-o", "merged.jsonl", "deep.jsonl"});
  expectRefused({r.exit_code, r.out, r.err}, {"deep.jsonl:2"});
  CHECK_FALSE(fs::exists(h.dir() / "merged.jsonl"));
}

TEST_CASE("a sweep run over its memory budget is out_of_memory even when it ends between polls", "[hostile]") {
  test::SweepHarness h("hostile-memory");
  h.writeJson("m.json", json::parse(R"({
    "families": [{"kind": "cluttered", "objects": [3], "seeds": [1]}],
    "robots": [1], "planners": ["greedy"], "time_limit_s": 60, "memory_limit_mb": 1
  })"));
  const auto r = h.mrcr({"sweep", "m.json", "-o", "out"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = test::resultLines(h.dir() / "out/results.jsonl");
  REQUIRE(lines.size() == 1);
  CHECK(lines[0]["status"] == "out_of_memory");
}
