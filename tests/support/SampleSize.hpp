// Sample sizes of the slow statistical and brute-force tests (generator statistics, reference
// motion, feasibility of generated rooms): the full sample in Release, a smaller one in the
// sanitizer builds (the asan and tsan presets; the compiler says so: GCC defines
// __SANITIZE_ADDRESS__ / __SANITIZE_THREAD__, clang answers __has_feature).
// Why: under ASan + UBSan those cases ran 40 to 80 s each, most of the gate's sanitizer stage,
// while what the sanitizers add (memory and undefined-behaviour errors) shows on a few rooms as
// well as on many; Release still runs every room. A smaller sample runs the same assertions on
// fewer rooms, with bounds that hold on those rooms (every room is seeded: the outcome is
// deterministic). MRCR_TEST_SMALL_SAMPLE=1 in the environment picks the smaller samples in any
// build, to check them in Release: `MRCR_TEST_SMALL_SAMPLE=1 build/release/mrcr_tests "[generator]"`.
#pragma once
#include <cstdlib>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MRCR_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define MRCR_SANITIZED 1
#endif
#endif

namespace mrcr::test {

// True in a sanitizer build or with MRCR_TEST_SMALL_SAMPLE=1.
inline bool smallSamples() {
#ifdef MRCR_SANITIZED
  return true;
#else
  const char* forced = std::getenv("MRCR_TEST_SMALL_SAMPLE");
  return forced != nullptr && std::strcmp(forced, "1") == 0;
#endif
}

// `full` normally, `small` (at least 1) under ASan or TSan.
inline int sampleSize(int full, int small) { return smallSamples() ? small : full; }

}  // namespace mrcr::test
