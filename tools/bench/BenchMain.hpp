// The bench programs: each tools/bench/bench_*.cpp is one program, registered by name
// (MRCR_BENCH_PROGRAM), and all of them are one executable, `mrcr_bench` (BenchPrograms.cpp),
// which runs the program its name says: `bench_large ...` (the build puts a link of that name
// beside it) or `mrcr_bench bench_large ...`.
// Why one executable: each program's own unit parsed CLI11, nlohmann-json and the engine's
// headers again, about 12 s of compile CPU each, a quarter of the Release build.
// A bench program stops at its first error (a missing instance file, a bad list argument such
// as "--ns 5,x") with one line on stderr and exit code 2, the way the mrcr command line does
// (tools/cli/main.cpp), rather than aborting on an uncaught exception.
#pragma once
#include <cstdio>
#include <exception>
#include <vector>

namespace mrcr::bench {

using ProgramMain = int (*)(int argc, char** argv);

struct Program {
  const char* name;  // what argv[0] (or mrcr_bench's first argument) is called: "bench_large"
  ProgramMain run;
};

// Every registered program, in registration order (a function-local static: the programs
// register from other units' static initialisers, whose order C++ leaves open).
inline std::vector<Program>& programs() {
  static std::vector<Program> all;
  return all;
}

struct RegisterProgram {
  RegisterProgram(const char* name, ProgramMain run) { programs().push_back({name, run}); }
};

inline int guardedMain(int argc, char** argv, ProgramMain body) noexcept {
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

// One line at the end of a bench program's file: MRCR_BENCH_PROGRAM(bench_large, benchMain).
#define MRCR_BENCH_PROGRAM(name, run) static const ::mrcr::bench::RegisterProgram mrcr_bench_program_##name{#name, run};
