// `mrcr report RESULTS --html -o FILE`: one self-contained page with the sweep's config and
// environment (the sidecar beside the results), the mean ± sd tables of experiments/Report.hpp,
// and inline SVG figures; planned against executed only when the rows carry executed makespans.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/RunCli.hpp"

using mrcr::test::runCli;

namespace {

// Result rows of two planners, k = 1 and 2, n = 5 and 6, two seeds; `executed` adds an executed
// makespan to each row.
void writeResults(const std::string& path, bool executed) {
  std::ofstream out(path);
  for (const std::string planner : {"greedy", "dp"})
    for (int k : {1, 2})
      for (int n : {5, 6})
        for (int seed : {1, 2}) {
          const double makespan = 100.0 * n / k + seed;
          nlohmann::json row = {{"kind", "cluttered"},  {"exit", "narrow"},
                                {"planner", planner},   {"lookahead", true},
                                {"robots", k},          {"objects", n},
                                {"seed", seed},         {"status", "solved"},
                                {"makespan", makespan}, {"ratio", makespan / (100.0 * n + seed)},
                                {"wall_s", 0.01 * n}};
          row["sweep"] = "abc";
          row["run"] = planner + "-" + std::to_string(k) + "-" + std::to_string(n) + "-" + std::to_string(seed);
          if (executed) row["executed_makespan"] = makespan * 1.1;
          out << row.dump() << "\n";
        }
}

}  // namespace

TEST_CASE("report --html writes config, environment, tables and figures in one file", "[view][report][cli]") {
  mrcr::test::TempDir dir;
  const std::string results = dir / "results.jsonl", page = dir / "report.html";
  writeResults(results, false);
  std::ofstream(dir / "results.sweep.json")
      << nlohmann::json{{"format", "mrcr-sweep/1"},
                        {"name", "demo-sweep"},
                        {"sweep", "abc"},
                        {"config", {{"name", "demo-sweep"}, {"robots", {1, 2}}}},
                        {"sessions", {{{"git_revision", "0123abcd"}, {"compiler", "GCC 12"}}}}}
             .dump();
  const auto r = runCli({"report", results, "--html", "-o", page});
  REQUIRE(r.exit_code == 0);
  const std::string html = mrcr::test::readWhole(page);
  CHECK_THAT(html, Catch::Contains("demo-sweep") && Catch::Contains("0123abcd") && Catch::Contains("GCC 12"));
  CHECK_THAT(html, Catch::Contains("Speed-up over one robot"));
  // 2 planners x 2 k x 2 n = 8 table rows; the n = 5 greedy k = 2 cell: ratios 0.5 and 0.502
  CHECK_THAT(html, Catch::Contains("<td class=\"n\">0.501 ± 0.001</td>"));
  // one ratio and one time chart per (kind, exit, k): 4 inline SVGs, no planned-vs-executed
  std::size_t charts = 0;
  for (auto at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++charts;
  CHECK(charts == 4);
  CHECK_THAT(html, !Catch::Contains("Planned against executed"));
  CHECK_THAT(html, !Catch::Contains("src=") && !Catch::Contains("href=") && !Catch::Contains("<link"));

  writeResults(results, true);
  REQUIRE(runCli({"report", results, "--html", "-o", page}).exit_code == 0);
  CHECK_THAT(mrcr::test::readWhole(page), Catch::Contains("Planned against executed"));
}

TEST_CASE("report --html needs -o, and -o needs --html", "[view][report][cli]") {
  mrcr::test::TempDir dir;
  const std::string results = dir / "results.jsonl";
  writeResults(results, false);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"report", results, "--html"}, {"report", results, "-o", dir / "x.html"}}) {
    const auto r = runCli(args);
    CHECK(r.exit_code == 2);
    CHECK(mrcr::test::lineCount(r.err) == 1);
  }
  CHECK(!std::filesystem::exists(dir / "x.html"));
}
