// mrcr_bench: the one executable of every bench program (BenchMain.hpp says why). It runs the
// program named by how it was called: `bench_large --n 100` through the link the build makes,
// or `mrcr_bench bench_large --n 100`; `mrcr_bench` alone lists the programs.
#include <cstdio>
#include <cstring>
#include <string_view>

#include "tools/bench/BenchMain.hpp"

namespace {

std::string_view baseName(const char* path) {
  const std::string_view p(path);
  const auto slash = p.rfind('/');
  return slash == std::string_view::npos ? p : p.substr(slash + 1);
}

void listPrograms(std::FILE* out) {
  std::fprintf(out, "usage: mrcr_bench PROGRAM [options] (or PROGRAM [options] through its link)\nprograms:");
  for (const auto& p : mrcr::bench::programs()) std::fprintf(out, " %s", p.name);
  std::fprintf(out, "\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string_view name = baseName(argv[0]);
  if (name == "mrcr_bench") {
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
      listPrograms(argc < 2 ? stderr : stdout);
      return argc < 2 ? 2 : 0;
    }
    ++argv;  // the program sees its own name as argv[0]
    --argc;
    name = argv[0];
  }
  for (const auto& p : mrcr::bench::programs()) {
    if (name == p.name) return mrcr::bench::guardedMain(argc, argv, p.run);
  }
  std::fprintf(stderr, "mrcr_bench: no bench program '%.*s'\n", static_cast<int>(name.size()), name.data());
  listPrograms(stderr);
  return 2;
}
