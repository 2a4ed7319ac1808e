// The Catch2 v2 test runner; every other file in tests/ holds test cases.
#define CATCH_CONFIG_MAIN
// Catch2's implementation compiles a std::regex (its Matches matcher); under -fsanitize=address
// GCC 12 then reports std::function members of libstdc++'s regex automaton as maybe used
// uninitialized, a known false positive (GCC bug 105616).
// Clang has no such warning and would reject the unknown group under -Werror (the fuzz build).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <catch2/catch.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
