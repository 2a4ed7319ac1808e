// Checks for numeric command-line options, shared by every subcommand (CLI11 validators run on
// the text before CLI11 converts it). A value must be the whole argument ("12abc" is refused,
// not read as 12), finite (no nan, inf) and inside the option's range; CLI11's own Range lets
// nan through (every comparison with nan is false), hence these.
#pragma once
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace mrcr::cli {

inline std::string numberText(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

// A real number in [lo, hi] (or (lo, hi] when `lo_exclusive`).
inline CLI::Validator realIn(double lo, double hi, bool lo_exclusive = false) {
  const std::string range = (lo_exclusive ? "(" : "[") + numberText(lo) + ", " + numberText(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double x = 0;
        const char* end = text.data() + text.size();
        const auto [stop, ec] = std::from_chars(text.data(), end, x);
        if (ec != std::errc() || stop != end || !std::isfinite(x))
          return "expected a finite number in " + range + ", got '" + text.substr(0, 40) + "'";
        if (x < lo || x > hi || (lo_exclusive && x == lo)) return "must be in " + range + ", got " + text.substr(0, 40);
        return "";
      },
      "REAL in " + range);
}

// An integer in [lo, hi], written in decimal.
inline CLI::Validator integerIn(std::int64_t lo, std::int64_t hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        std::int64_t x = 0;
        const char* end = text.data() + text.size();
        const auto [stop, ec] = std::from_chars(text.data(), end, x);
        if (ec == std::errc::result_out_of_range) return "must be in " + range + ", got " + text.substr(0, 40);
        if (ec != std::errc() || stop != end)
          return "expected an integer in " + range + ", got '" + text.substr(0, 40) + "'";
        if (x < lo || x > hi) return "must be in " + range + ", got " + text;
        return "";
      },
      "INT in " + range);
}

// A seed: any unsigned 64-bit integer.
inline CLI::Validator seedValue() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t x = 0;
        const char* end = text.data() + text.size();
        const auto [stop, ec] = std::from_chars(text.data(), end, x);
        if (ec != std::errc() || stop != end)
          return "expected an integer in [0, 18446744073709551615], got '" + text.substr(0, 40) + "'";
        return "";
      },
      "UINT64");
}

}  // namespace mrcr::cli
