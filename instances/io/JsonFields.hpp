// JsonFields: strict, field-by-field reading of a JSON input file (MODEL.md "Instance file",
// "Plan file"; docs/experiments.md "Config (JSON)": unknown fields are an error, not ignored). The
// one strict field reader of input files (instances, plans, sweep configs). Every failure is an
// InputError of the form "<file>: <path>: <problem>", e.g. "inst.json: robot.radius: must be
// positive" or "fig8.json: planners[2].lookahead: expected "on"|"off"|[...], got 3".
#pragma once
#include <array>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mrcr {

// The longest string field accepted (names, formats): a name is printed in every summary line,
// which is also why string fields may hold no control characters (a newline or an escape
// sequence in a name would forge or garble terminal output).
inline constexpr std::size_t kMaxStringBytes = 4096;

// Why `text` may not be a string field's value ("" when it may): too long or control characters.
std::string stringFieldProblem(const std::string& text);

class JsonFields {
 public:
  // An object: `path` names it inside the file ("" for the top level, "exits[0]", ...).
  // Throws when `j` is not a JSON object.
  JsonFields(const nlohmann::json& j, std::string source, std::string path);
  // Any value at `path` (a sweep config's field may be a name, a list or an object): its type is
  // checked by the reading below (an object's by rejectUnknown).
  static JsonFields value(const nlohmann::json& j, std::string source, std::string path);

  // ---- Fields of an object, by key (instances, plans).
  bool has(const char* key) const { return j_->contains(key); }
  // Required fields; wrong types are errors. Numbers must be finite.
  double number(const char* key) const;
  double positiveNumber(const char* key) const;
  // A number in (lo, hi] (lo exclusive: lengths and times must be positive); lo >= 0 says
  // "must be positive" for a value <= 0, as positiveNumber.
  double numberIn(const char* key, double lo, double hi) const;
  long long integer(const char* key) const;
  std::string string(const char* key) const;
  std::array<double, 2> numberPair(const char* key) const;  // [a, b]
  const nlohmann::json& array(const char* key) const;
  JsonFields object(const char* key) const;
  bool boolean(const char* key) const;  // true or false
  // An integer that fits in an int ("out of range" otherwise).
  int intValue(const char* key) const;
  // A required field (`field`) or an optional one, of any type, for the value reading below.
  JsonFields field(const char* key) const;
  std::optional<JsonFields> optional(const char* key) const;

  // Every key of the object must be one of `allowed` (and the value must be an object).
  void rejectUnknown(std::initializer_list<const char*> allowed) const;

  // ---- The value itself (sweep configs): each failure shows the value found, cut short.
  std::vector<JsonFields> elements() const;  // a non-empty array
  std::string asString() const;              // non-empty
  int asInteger(int min, int max = std::numeric_limits<int>::max()) const;
  double asNumber(double min_exclusive, double max = std::numeric_limits<double>::max()) const;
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

  // The value itself, for a field kept as JSON (a plan's free-form stats, planner options).
  const nlohmann::json& json() const { return *j_; }
  // "<path>.<key>" (or "<key>" at the top level): how messages name a field.
  std::string fieldName(const char* key) const;
  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const char* key, const std::string& problem) const;
  // A problem of the value itself: "<source>: <path>: <problem>" ("<source>: <problem>" at the top).
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  struct AnyValue {};
  JsonFields(AnyValue, const nlohmann::json& j, std::string source, std::string path);
  const nlohmann::json& require(const char* key) const;

  const nlohmann::json* j_;  // a pointer, not a reference: fields are copied into vectors and optionals
  std::string source_;
  std::string path_;
};

// A short name of a JSON value's type for messages ("string", "number", "array", ...).
const char* jsonTypeName(const nlohmann::json& j);

}  // namespace mrcr
