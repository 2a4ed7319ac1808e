// libFuzzer target: the instance loader (instances/io/InstanceIO, MODEL.md "Instance file").
// Feeds: arbitrary bytes as the text of an instance file, read by loadInstance (the function
// behind every command that takes an instance). An accepted instance is also written back with
// formatInstance and read again, since a saved instance must always load (nothing is lost).
// Finding: a crash, a sanitizer report, an exception other than InputError (the engine's bad-input
// error: one line, exit code 2), a saved instance that does not load again, a timeout or running
// out of memory. Seeds: instances/default.json and instances/paper/*.json; dictionary
// tests/fuzz/dict/instance.dict. Run by tools/scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "engine/model/InputError.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/fuzz/MemFile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const mrcr::fuzz::MemFile file(data, size);
  mrcr::Instance instance;
  try {
    instance = mrcr::loadInstance(file.path());
  } catch (const mrcr::InputError&) {
    return 0;  // bad input, reported as it should be
  }
  try {
    (void)mrcr::parseInstance(nlohmann::json::parse(mrcr::formatInstance(instance)), "round trip");
  } catch (const mrcr::InputError&) {
    std::abort();  // the engine would write a file it refuses to read
  }
  return 0;
}
