// `mrcr execute` on the command line (MODEL.md "Robot-robot separation"; COMMON rule on bad
// input): the executed plan passes `mrcr validate` as a separated plan, two runs with the same
// seed write byte-identical files, and bad input exits 2 with one line and writes nothing.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/RunCli.hpp"

using namespace mrcr;
using test::runCli;

namespace {

const std::string kDefault = std::string(MRCR_SOURCE_DIR) + "/instances/default.json";

}  // namespace

TEST_CASE("execute writes a separated plan that validate accepts; same seed, same bytes", "[execute][cli]") {
  test::TempDir dir;
  const std::string plan = dir / "plan.json", a = dir / "a.json", b = dir / "b.json";
  REQUIRE(runCli({"solve", kDefault, "--robots", "3", "--planner", "greedy", "-o", plan}).exit_code == 0);
  const auto run = runCli({"execute", kDefault, plan, "-o", a, "--method", "orca", "--no-wall-time"});
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  CHECK(test::lineCount(run.out) == 1);
  const auto valid = runCli({"validate", kDefault, a});
  INFO(valid.out);
  CHECK(valid.exit_code == 0);
  CHECK(valid.out.find("(separated") != std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(test::readWhole(a));
  CHECK(j.at("separated") == true);
  const auto& x = j.at("stats").at("execution");
  for (const char* key :
       {"method", "source_planner", "planned_makespan", "executed_makespan", "min_separation", "steps", "stalls"})
    CHECK(x.contains(key));
  CHECK_FALSE(x.contains("wall_s"));
  REQUIRE(runCli({"execute", kDefault, plan, "-o", b, "--no-wall-time"}).exit_code == 0);
  CHECK(test::readWhole(a) == test::readWhole(b));
  // By default the wall time is recorded.
  REQUIRE(runCli({"execute", kDefault, plan, "-o", b, "--seed", "9"}).exit_code == 0);
  CHECK(nlohmann::json::parse(test::readWhole(b)).at("stats").at("execution").contains("wall_s"));
}

TEST_CASE("bad execute input exits 2 with one line and writes nothing", "[execute][cli]") {
  test::TempDir dir;
  const std::string plan = dir / "plan.json", out = dir / "out.json", other = dir / "other.json";
  REQUIRE(runCli({"solve", kDefault, "--robots", "2", "--planner", "greedy", "-o", plan}).exit_code == 0);
  REQUIRE(runCli({"generate", "--kind", "scattered", "--objects", "4", "--seed", "2", "-o", other}).exit_code == 0);
  nlohmann::json tampered = nlohmann::json::parse(test::readWhole(plan));
  tampered["trips"][0]["object"] = 999;
  const std::string bad_object = dir / "bad_object.json";
  std::ofstream(bad_object) << tampered.dump();
  const std::vector<std::vector<std::string>> cases = {
      {"execute", kDefault, dir / "missing.json", "-o", out},           // no such plan
      {"execute", other, plan, "-o", out},                              // plan of another instance
      {"execute", kDefault, bad_object, "-o", out},                     // object not in the instance
      {"execute", kDefault, plan, "-o", out, "--time-step", "0"},       // bad step
      {"execute", kDefault, plan, "-o", out, "--method", "rvo"},        // unknown method
      {"execute", kDefault, plan, "-o", dir / "no/such/dir/out.json"},  // cannot write
  };
  for (const auto& args : cases) {
    const auto r = runCli(args);
    INFO(args[2] << " " << args.back() << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(test::lineCount(r.err) == 1);
    CHECK_FALSE(std::filesystem::exists(out));
  }
}
