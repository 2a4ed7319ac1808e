// What a sweep leaves for people and clusters: the results file's
// torn-line handling, the markdown report's cells, and the Slurm array grouping.
#include <catch2/catch.hpp>

#include "engine/model/InputError.hpp"
#include "experiments/Report.hpp"
#include "experiments/ResultStore.hpp"
#include "experiments/SlurmScript.hpp"
#include "experiments/SweepConfig.hpp"
#include "tests/support/SweepHarness.hpp"

using namespace mrcr::runner;
using nlohmann::json;

TEST_CASE("a results file: torn last line cut, damage elsewhere refused", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-store");
  const auto path = h.dir() / "r.jsonl";
  {
    ResultStore store(path, "s1");
    store.append({{"sweep", "s1"}, {"run", "a"}});
    store.append({{"sweep", "s1"}, {"run", "b"}});
    CHECK_THROWS(store.append({{"sweep", "s1"}, {"run", "a"}}));  // never twice
    // A second writer of the same file is refused while the first holds it.
    CHECK_THROWS_WITH(ResultStore(path, "s1"), Catch::Contains("another sweep is writing"));
  }
  std::ofstream(path, std::ios::app) << R"({"sweep":"s1","run":"c")";  // no newline: torn
  {
    ResultStore store(path, "s1");
    CHECK(store.size() == 2);
    CHECK(store.cutTornBytes() > 0);
    CHECK_FALSE(store.recorded("c"));
    store.append({{"sweep", "s1"}, {"run", "c"}});
  }
  CHECK(mrcr::test::resultLines(path).size() == 3);
  CHECK_THROWS_WITH(ResultStore(path, "s2"), Catch::Contains("holds results of sweep s1"));

  h.write("bad.jsonl", "{\"sweep\":\"s\",\"run\":\"a\"}\nnot json\n{\"sweep\":\"s\",\"run\":\"b\"}\n");
  CHECK_THROWS_WITH(readResultFile(h.dir() / "bad.jsonl"),
                    Catch::Contains("bad.jsonl:2: not a JSON line: line 1, column 2: malformed JSON") &&
                        Catch::EndsWith("(the file is damaged: remove that line)"));
}

TEST_CASE("the report gives mean and spread per cell and the speed-up over one robot", "[sweep]") {
  std::vector<json> lines;
  auto line = [&](int k, int seed, const char* status, double makespan, double t1, double wall) {
    json j = {{"kind", "cluttered"}, {"exit", "narrow"},     {"planner", "greedy"},    {"lookahead", true},
              {"robots", k},         {"objects", 10},        {"seed", seed},           {"rep", 1},
              {"status", status},    {"makespan", makespan}, {"ratio", makespan / t1}, {"stats", {{"wall_s", wall}}}};
    if (std::string(status) != "solved") j["makespan"] = nullptr, j["ratio"] = nullptr;
    lines.push_back(j);
  };
  line(1, 1, "solved", 100, 100, 1.0);
  line(1, 2, "solved", 120, 120, 3.0);
  line(2, 1, "solved", 60, 100, 0.5);
  line(2, 2, "solved", 66, 120, 0.5);
  line(2, 3, "timeout", 0, 1, 9.0);
  const std::string report = markdownReport(lines);
  INFO(report);
  // k = 2: ratios 0.6 and 0.55 -> mean 0.575, sd 0.035; the timeout is counted, not averaged.
  CHECK_THAT(
      report,
      Catch::Contains("| cluttered | narrow | greedy | on | 2 | 10 | 3 | 2 | 0.575 ± 0.035 | 0.5 ± 0 | 1 timeout |"));
  CHECK_THAT(report,
             Catch::Contains("| cluttered | narrow | greedy | on | 1 | 10 | 2 | 2 | 1.000 ± 0.000 | 2 ± 1.4 | - |"));
  // Speed-up: 100/60 = 1.667 and 120/66 = 1.818 -> 1.74 ± 0.11.
  CHECK_THAT(report, Catch::Contains("| cluttered | narrow | greedy | on | 2 | 10 | 2 | 1.74 ± 0.11 |"));
}

TEST_CASE("the Slurm scripts group runs into at most max-array tasks", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-slurm");
  const SweepConfig config = parseSweepConfig(json::parse(R"({
    "name": "fig", "families": [{"kind": "scattered", "objects": [5], "seeds": [1]}],
    "robots": [1], "planners": ["greedy"], "time_limit_s": 60, "memory_limit_mb": 1000
  })"),
                                              "fig.json", ".", nullptr);
  SlurmOptions options;
  options.script_dir = h.dir() / "slurm";
  options.config = "/abs/fig.json";
  options.out_dir = "/abs/out";
  options.mrcr = "/abs/mrcr";
  options.max_array = 4;
  const SlurmScripts s = emitSlurm(config, 10, options);
  CHECK(s.tasks == 4);
  CHECK(s.runs_per_task == 3);
  const std::string array = mrcr::test::readWhole(s.array_script);
  CHECK_THAT(array, Catch::Contains("#SBATCH --array=0-3\n"));
  CHECK_THAT(array, Catch::Contains("--shard \"${SLURM_ARRAY_TASK_ID}/4\""));
  CHECK_THAT(array, Catch::Contains("#SBATCH --mem=1512M\n"));
  const std::string merge = mrcr::test::readWhole(s.merge_script);
  CHECK_THAT(merge, Catch::Contains("merge --require-complete -o '/abs/out/results.jsonl'"));
  CHECK_THAT(merge, Catch::Contains("'/abs/out/results.shard-3-of-4.jsonl'"));
  CHECK_THAT(mrcr::test::readWhole(s.submit_script), Catch::Contains("--dependency=afterok:"));
  // Fewer runs than max-array: one run per task.
  CHECK(emitSlurm(config, 3, options).tasks == 3);
}

TEST_CASE("tools/plot_results.py turns results into PNG and PDF figures", "[sweep][plot]") {
  mrcr::test::SweepHarness h("sweep-plot");
  std::string lines;
  for (int k : {1, 2})
    for (int n : {5, 6})
      for (int seed : {1, 2}) {
        const double makespan = 100.0 * n / k + seed;
        lines += json{{"sweep", "s"},
                      {"run", std::to_string(k * 100 + n * 10 + seed)},
                      {"kind", "cluttered"},
                      {"exit", "narrow"},
                      {"planner", "greedy"},
                      {"lookahead", k == 2},
                      {"robots", k},
                      {"objects", n},
                      {"seed", seed},
                      {"rep", 1},
                      {"status", "solved"},
                      {"makespan", makespan},
                      {"T1", nullptr},
                      {"wall_s", 0.1},
                      {"stats", {{"wall_s", 0.01 * n}}}}
                     .dump() +
                 "\n";
      }
  h.write("r.jsonl", lines);
  const std::string command = std::string(MRCR_SOURCE_DIR) + "/tools/plot_results.py " +
                              (h.dir() / "r.jsonl").string() + " -o " + (h.dir() / "fig").string() + " > " +
                              (h.dir() / "plot.log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  INFO(mrcr::test::readWhole(h.dir() / "plot.log"));
  REQUIRE(status == 0);
  CHECK(mrcr::test::readWhole(h.dir() / "fig.png").substr(1, 3) == "PNG");
  CHECK(mrcr::test::readWhole(h.dir() / "fig.pdf").substr(0, 5) == "%PDF-");
  // No T1 in these runs: the ratio falls back to makespan / the k = 1 makespan of each instance.
  CHECK_THAT(mrcr::test::readWhole(h.dir() / "plot.log"), Catch::Contains("8 solved runs of 8"));
}
