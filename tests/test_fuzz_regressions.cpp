// Replays the inputs the fuzzers found (tests/fuzz/regressions/<target>/, one folder per target of
// tests/fuzz/) through the same loaders the fuzz targets feed, in the ordinary Release and ASan
// builds: each must load or fail with the engine's bad-input error (InputError: one line naming
// the file), never another exception, a crash or a sanitizer report. The same files are also
// given to the command line, which must then finish normally (README "Exit codes": 0 done, 1 a
// check failed) or refuse the file with exit code 2 and one line on stderr.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "engine/model/InputError.hpp"
#include "engine/plan/PlanJson.hpp"
#include "experiments/SweepConfig.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/RunCli.hpp"

namespace fs = std::filesystem;
using mrcr::InputError;

namespace {

std::vector<std::string> regressionInputs(const std::string& target) {
  const fs::path dir = fs::path(MRCR_SOURCE_DIR) / "tests/fuzz/regressions" / target;
  std::vector<std::string> inputs;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file()) inputs.push_back(entry.path().string());
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

// Loads every input of `target`: each loads, or is refused with a one-line message naming it.
void replay(const std::string& target, const std::function<void(const std::string&)>& load) {
  const auto inputs = regressionInputs(target);
  REQUIRE_FALSE(inputs.empty());
  for (const std::string& input : inputs) {
    INFO(input);
    try {
      load(input);
      SUCCEED("loaded");
    } catch (const InputError& e) {
      const std::string message = e.what();
      CHECK(message.rfind(input + ": ", 0) == 0);
      CHECK(message.find('\n') == std::string::npos);
    } catch (const std::exception& e) {
      FAIL("not a bad-input error: " << e.what());
    }
  }
}

// The command line on every input of `target`: exit 0 or 1, or exit 2 with one line on stderr.
void replayCli(const std::string& target, const std::function<std::vector<std::string>(const std::string&)>& args) {
  for (const std::string& input : regressionInputs(target)) {
    INFO(input);
    const mrcr::test::CliResult r = mrcr::test::runCli(args(input));
    INFO(r.err);
    REQUIRE((r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2));
    if (r.exit_code == 2) CHECK(mrcr::test::lineCount(r.err) == 1);
  }
}

}  // namespace

TEST_CASE("instance inputs found by fuzz_instance load or are refused as bad input", "[fuzz-regressions]") {
  replay("instance", [](const std::string& path) { (void)mrcr::loadInstance(path); });
  replayCli("instance", [](const std::string& path) { return std::vector<std::string>{"inspect", path}; });
}

TEST_CASE("plan inputs found by fuzz_plan load or are refused as bad input", "[fuzz-regressions]") {
  replay("plan", [](const std::string& path) { (void)mrcr::loadPlan(path); });
  const std::string instance = std::string(MRCR_SOURCE_DIR) + "/instances/default.json";
  replayCli("plan", [&](const std::string& path) { return std::vector<std::string>{"validate", instance, path}; });
}

TEST_CASE("sweep configs found by fuzz_sweep_config load or are refused as bad input", "[fuzz-regressions]") {
  replay("sweep_config", [](const std::string& path) { (void)mrcr::runner::loadSweepConfig(path, nullptr); });
  replayCli("sweep_config", [](const std::string& path) { return std::vector<std::string>{"sweep", "--list", path}; });
}
