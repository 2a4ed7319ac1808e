// libFuzzer target: the sweep config (experiments/SweepConfig, docs/experiments.md "Config").
// Feeds: arbitrary bytes as the text of a sweep config, read by loadSweepConfig (what
// `mrcr sweep CONFIG` reads first). The planner names accepted are the engine's (`mrcr planners`),
// listed here so that the target needs only the config parser and not the planners themselves.
// Finding: a crash, a sanitizer report, an exception other than InputError (the engine's bad-input
// error: one line, exit code 2), a timeout or running out of memory. Seeds: experiments/paper/*.json
// and experiments/quick/*.json; dictionary tests/fuzz/dict/sweep_config.dict. Run by
// tools/scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "engine/model/InputError.hpp"
#include "experiments/SweepConfig.hpp"
#include "tests/fuzz/MemFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::set<std::string> planners = {"greedy", "crp-dp", "mcts", "dp", "dp-pareto", "astar"};
  const mrcr::fuzz::MemFile file(data, size);
  try {
    (void)mrcr::runner::loadSweepConfig(file.path(), [](const std::string& name) { return planners.count(name) > 0; });
  } catch (const mrcr::InputError&) {
    // bad input, reported as it should be
  }
  return 0;
}
