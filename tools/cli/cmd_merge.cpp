// `mrcr merge -o OUT SHARD...`: joins the results files of a sweep's shards.
// Exit 0 merged, 1 incomplete with --require-complete, 2 files that cannot be merged.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "experiments/MergeResults.hpp"
#include "tools/cli/Command.hpp"

namespace {

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out;
  bool require_complete = false;
};

int runMerge(const MergeArgs& args) {
  const std::vector<std::filesystem::path> inputs(args.inputs.begin(), args.inputs.end());
  const auto summary = mrcr::runner::mergeResults(inputs, args.out);
  for (const std::string& file : summary.torn_files)
    std::cerr << "mrcr merge: " << file << ": torn last line left out\n";
  const bool complete = summary.runs_total && summary.runs == *summary.runs_total;
  std::cout << nlohmann::json{{"sweep", summary.sweep_id},
                              {"results", args.out},
                              {"runs", summary.runs},
                              {"runs_total",
                               summary.runs_total ? nlohmann::json(*summary.runs_total) : nlohmann::json()},
                              {"complete", complete}}
                   .dump()
            << "\n";
  if (args.require_complete && !complete) {
    std::cerr << "mrcr merge: " << summary.runs << " runs merged, the sweep has "
              << (summary.runs_total ? std::to_string(*summary.runs_total) : "an unknown number of")
              << " (no sidecar?)\n";
    return 1;
  }
  return 0;
}

mrcr::cli::RegisterCommand mergeCommand{
    "merge", "join the results files of a sweep's shards", [](CLI::App& sub) {
      auto args = std::make_shared<MergeArgs>();
      sub.add_option("results", args->inputs, "shard results files (.jsonl)")->required();
      sub.add_option("-o,--output", args->out, "merged results file")->required();
      sub.add_flag("--require-complete", args->require_complete, "exit 1 unless every run of the sweep is present");
      return [args] { return runMerge(*args); };
    }};

}  // namespace
