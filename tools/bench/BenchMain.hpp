// The bench programs' main: a bench program stops at its first error (a missing instance file,
// a bad list argument such as "--ns 5,x") with one line on stderr and exit code 2, the way the
// mrcr command line does (tools/cli/main.cpp), rather than aborting on an uncaught exception.
#pragma once
#include <cstdio>
#include <exception>

namespace mrcr::bench {

template <class Body>
int guardedMain(int argc, char** argv, Body body) noexcept {
  try {
    return body(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: error: unknown exception\n", argv[0]);
  }
  return 2;
}

}  // namespace mrcr::bench
