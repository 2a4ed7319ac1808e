// libFuzzer target: the plan reader (engine/plan/PlanJson, MODEL.md "Plan file").
// Feeds: arbitrary bytes as the text of a plan file, read by loadPlan (what `mrcr validate`,
// `mrcr inspect` and the sweep runner read plans with). The reader is structural only; the rules
// of the model are the validator's and are not fuzzed here.
// Finding: a crash, a sanitizer report, an exception other than InputError (the engine's bad-input
// error: one line, exit code 2), a timeout or running out of memory. Seeds: the small plans of
// tests/fuzz/corpus/plan/ (written by `mrcr solve` on bundled instances); dictionary
// tests/fuzz/dict/plan.dict. Run by tools/scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>

#include "engine/model/InputError.hpp"
#include "engine/plan/PlanJson.hpp"
#include "tests/fuzz/MemFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const mrcr::fuzz::MemFile file(data, size);
  try {
    (void)mrcr::loadPlan(file.path());
  } catch (const mrcr::InputError&) {
    // bad input, reported as it should be
  }
  return 0;
}
