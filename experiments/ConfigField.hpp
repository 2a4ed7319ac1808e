// ConfigField: a JSON value together with its key path, so that every mistake in a sweep config
// is reported as one line naming the file and the key, e.g.
//   fig8.json: planners[2].lookahead: expected "on"|"off"|["on","off"], got 3
// (the schema itself is in SweepConfig.cpp and docs/experiments.md).
#pragma once
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mrcr::runner {

class ConfigField {
 public:
  ConfigField(const nlohmann::json& value, std::string source, std::string path = "");

  const nlohmann::json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  // Throws InputError "<source>: <path>: <what>" (or "<source>: <what>" at the root).
  [[noreturn]] void fail(const std::string& what) const;

  // Object access. requireObject() also rejects any key not in `known`.
  void requireObject(std::initializer_list<const char*> known) const;
  bool has(const char* key) const;
  ConfigField operator[](const char* key) const;     // the key must exist
  std::optional<ConfigField> optional(const char* key) const;

  // Array access.
  std::vector<ConfigField> elements() const;         // must be a non-empty array

  // Scalars, each failing with the expected type and the value found.
  std::string string() const;
  int integer(int min, int max = std::numeric_limits<int>::max()) const;
  double number(double min_exclusive, double max = std::numeric_limits<double>::max()) const;
  // One of `choices`, e.g. "on"|"off".
  std::string choice(const std::vector<std::string>& choices) const;
  // A choice or a non-empty array of distinct choices: "on", or ["on", "off"].
  std::vector<std::string> choices(const std::vector<std::string>& choices) const;
  // Integers in [min, max]: [5, 10, 15] or {"from": 5, "to": 15, "step": 5} (step defaults
  // to 1), at most kMaxListLength values.
  std::vector<int> integerList(int min, int max = std::numeric_limits<int>::max()) const;
  static constexpr long long kMaxListLength = 100'000;

  // How a value looks in a message: short JSON, cut after 40 characters.
  static std::string shown(const nlohmann::json& value);

 private:
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
};

}  // namespace mrcr::runner
