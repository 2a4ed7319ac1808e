// The one way the engine reads an input file and parses JSON (instances, plans, sweep configs,
// results lines, sidecars): bad input is an InputError naming the file and where, never a crash.
//
// Reading (readInputFile): only regular files; a directory is "is a directory", a FIFO or device
// is refused (a FIFO would block), and at most kMaxInputBytes are read.
// Parsing (parseJson): before nlohmann builds its tree, a SAX pass (nlohmann's SAX parser does not
// recurse) checks that
//  - nesting is at most kMaxJsonDepth levels: the engine's formats nest at most about 6 levels,
//    and a tree 100 000 levels deep would overflow the stack in nlohmann's recursive code;
//  - no object repeats a key (JSON leaves the meaning open; nlohmann keeps the last silently);
//  - every number is finite (1e309 overflows a double).
// Messages: "<source>: line L, column C: <problem>" for syntax and numbers, "<source>: <path>:
// duplicate key \"k\"" for keys (path as "objects[3].center").
#pragma once
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace mrcr {

constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;  // 1 GiB: any results file of a sweep
constexpr int kMaxJsonDepth = 64;

// The whole file; throws InputError "<path>: cannot open (<reason>)".
std::string readInputFile(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

// Parses `text` (from `source`, for messages) under the rules above.
nlohmann::json parseJson(const std::string& text, const std::string& source);

// readInputFile + parseJson.
nlohmann::json loadJsonFile(const std::string& path);

// How a value read from input appears inside a message: control characters escaped (so a
// message stays one line) and cut to `max_chars` with "..." (so a 50 MB string is not echoed).
std::string shownText(const std::string& text, std::size_t max_chars = 80);

}  // namespace mrcr
