// Shards and merging: the shards of a sweep, merged, hold exactly the
// runs of the unsharded sweep with the same statuses and (deterministic planners) the same
// makespans; merging refuses shards of different sweeps and runs recorded twice.
#include <catch2/catch.hpp>

#include "tests/support/SampleSize.hpp"
#include "tests/support/SweepHarness.hpp"

using nlohmann::json;

namespace {

const char* kConfig = R"({
  "name": "shards",
  "families": [{"kind": "cluttered", "objects": [4, 5], "seeds": [1, 2]}],
  "robots": [1, 2], "planners": ["greedy", "crp-dp"], "time_limit_s": 30
})";

// What must agree between two records of the same run.
json outcome(const json& line) {
  return {line["status"],  line["makespan"], line["T1"],      line["lower_bound"], line["ratio"],
          line["planner"], line["robots"],   line["objects"], line["seed"]};
}

}  // namespace

TEST_CASE("shards merged equal the unsharded sweep", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-shards");
  // 16 runs; under sanitizers seed 1 only, 8 runs (tests/support/SampleSize.hpp).
  const bool small = mrcr::test::smallSamples();
  if (small) {
    json config = json::parse(kConfig);
    config["families"][0]["seeds"] = {1};
    h.writeJson("shards.json", config);
  } else {
    h.write("shards.json", kConfig);
  }
  const std::size_t runs = small ? 8 : 16;
  const auto whole = h.mrcr({"sweep", "shards.json", "-o", "whole", "--jobs", "2"});
  INFO(whole.err);
  REQUIRE(whole.exit_code == 0);
  std::vector<std::string> shard_files;
  for (int i = 0; i < 3; ++i) {
    const auto r = h.mrcr({"sweep", "shards.json", "-o", "sharded", "--shard", std::to_string(i) + "/3"});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    shard_files.push_back("sharded/results.shard-" + std::to_string(i) + "-of-3.jsonl");
  }

  // Two shards are not the whole sweep: --require-complete says so.
  auto partial = h.mrcr({"merge", "--require-complete", "-o", "partial.jsonl", shard_files[0], shard_files[1]});
  CHECK(partial.exit_code == 1);

  std::vector<std::string> args = {"merge", "--require-complete", "-o", "merged.jsonl"};
  args.insert(args.end(), shard_files.begin(), shard_files.end());
  const auto merged = h.mrcr(args);
  INFO(merged.err);
  REQUIRE(merged.exit_code == 0);
  CHECK(json::parse(merged.out)["complete"] == true);

  std::size_t dup = 0;
  const auto a = mrcr::test::byRun(mrcr::test::resultLines(h.dir() / "whole/results.jsonl"));
  const auto b = mrcr::test::byRun(mrcr::test::resultLines(h.dir() / "merged.jsonl"), &dup);
  CHECK(dup == 0);
  REQUIRE(a.size() == runs);
  REQUIRE(b.size() == a.size());
  for (const auto& [run, line] : a) {
    INFO(run);
    REQUIRE(b.count(run) == 1);
    CHECK(line["status"] == "solved");
    CHECK(outcome(b.at(run)) == outcome(line));
  }
  // The merged sidecar keeps the config and every shard's session.
  const json sidecar = json::parse(mrcr::test::readWhole(h.dir() / "merged.sweep.json"));
  CHECK(sidecar["sweep"] == json::parse(whole.out)["sweep"]);
  CHECK(sidecar["sessions"].size() == 3);
  CHECK(sidecar["config"]["name"] == "shards");
}

TEST_CASE("merge refuses results of different sweeps and runs recorded twice", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-merge-mix");
  h.write("shards.json", kConfig);
  auto other = json::parse(kConfig);
  other["robots"] = {3};
  h.writeJson("other.json", other);
  REQUIRE(h.mrcr({"sweep", "shards.json", "-o", "a", "--shard", "0/4"}).exit_code == 0);
  REQUIRE(h.mrcr({"sweep", "other.json", "-o", "b", "--shard", "1/4"}).exit_code == 0);

  const auto mixed = h.mrcr({"merge", "-o", "m.jsonl", "a/results.shard-0-of-4.jsonl", "b/results.shard-1-of-4.jsonl"});
  CHECK(mixed.exit_code == 2);
  REQUIRE(mixed.errLines().size() == 1);
  CHECK_THAT(mixed.errLines()[0], Catch::Contains("b/results.shard-1-of-4.jsonl:1: belongs to sweep"));
  CHECK_FALSE(std::filesystem::exists(h.dir() / "m.jsonl"));

  const auto twice = h.mrcr({"merge", "-o", "m.jsonl", "a/results.shard-0-of-4.jsonl", "a/results.shard-0-of-4.jsonl"});
  CHECK(twice.exit_code == 2);
  CHECK_THAT(twice.err, Catch::Contains("is also in"));
  CHECK_FALSE(std::filesystem::exists(h.dir() / "m.jsonl"));
}
