// JsonFields: strict, field-by-field reading of one JSON object of an input file (MODEL.md
// "Instance file", "Plan file": unknown fields are an error, not ignored). The one strict field
// reader of input files (instances, plans). Every failure is an InputError of
// the form "<file>: <path>: <problem>", e.g. "inst.json: robot.radius: must be positive".
#pragma once
#include <array>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

namespace mrcr {

// The longest string field accepted (names, formats): a name is printed in every summary line,
// which is also why string fields may hold no control characters (a newline or an escape
// sequence in a name would forge or garble terminal output).
inline constexpr std::size_t kMaxStringBytes = 4096;

// Why `text` may not be a string field's value ("" when it may): too long or control characters.
// Shared by every strict reader (instances, plans, sweep configs).
std::string stringFieldProblem(const std::string& text);

class JsonFields {
 public:
  // `path` names this object inside the file ("" for the top level, "exits[0]", ...).
  // Throws when `j` is not a JSON object.
  JsonFields(const nlohmann::json& j, std::string source, std::string path);

  bool has(const char* key) const { return j_.contains(key); }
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
  // The object itself, for a field kept as JSON (a plan's free-form stats).
  const nlohmann::json& json() const { return j_; }

  // Every key of the object must be one of `allowed`.
  void rejectUnknown(std::initializer_list<const char*> allowed) const;

  // "<path>.<key>" (or "<key>" at the top level): how messages name a field.
  std::string fieldName(const char* key) const;
  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const char* key, const std::string& problem) const;

 private:
  const nlohmann::json& require(const char* key) const;

  const nlohmann::json& j_;
  std::string source_;
  std::string path_;
};

// A short name of a JSON value's type for messages ("string", "number", "array", ...).
const char* jsonTypeName(const nlohmann::json& j);

}  // namespace mrcr
