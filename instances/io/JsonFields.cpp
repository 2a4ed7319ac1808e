// JsonFields: strict field-by-field reading with messages naming file and field (JsonFields.hpp).
#include "instances/io/JsonFields.hpp"

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "engine/model/InputError.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr {

std::string stringFieldProblem(const std::string& text) {
  if (text.size() > kMaxStringBytes) return "longer than " + std::to_string(kMaxStringBytes) + " bytes";
  for (const unsigned char c : text)
    if (c < 0x20 || c == 0x7f) return "control characters are not allowed, got \"" + shownText(text) + "\"";
  return "";
}

const char* jsonTypeName(const nlohmann::json& j) {
  if (j.is_boolean()) return "boolean";
  if (j.is_number()) return "number";
  return j.type_name();  // "null", "string", "array", "object"
}

JsonFields::JsonFields(const nlohmann::json& j, std::string source, std::string path)
    : j_(j), source_(std::move(source)), path_(std::move(path)) {
  if (!j_.is_object())
    throw InputError(source_ + ": " + (path_.empty() ? std::string("top level") : path_) +
                     ": expected an object, got " + jsonTypeName(j_));
}

std::string JsonFields::fieldName(const char* key) const {
  return path_.empty() ? std::string(key) : path_ + "." + key;
}

void JsonFields::fail(const char* key, const std::string& problem) const {
  throw InputError(source_ + ": " + fieldName(key) + ": " + problem);
}

const nlohmann::json& JsonFields::require(const char* key) const {
  const auto it = j_.find(key);
  if (it == j_.end()) fail(key, "missing required field");
  return *it;
}

double JsonFields::number(const char* key) const {
  const nlohmann::json& v = require(key);
  if (!v.is_number()) fail(key, std::string("expected a number, got ") + jsonTypeName(v));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

double JsonFields::positiveNumber(const char* key) const {
  const double x = number(key);
  if (!(x > 0)) fail(key, "must be positive, got " + nlohmann::json(x).dump());
  return x;
}

double JsonFields::numberIn(const char* key, double lo, double hi) const {
  const double x = lo >= 0 ? positiveNumber(key) : number(key);
  char text[96] = {};
  if (!(x > lo)) std::snprintf(text, sizeof text, "must be greater than %g, got %.17g", lo, x);
  else if (!(x <= hi)) std::snprintf(text, sizeof text, "must be at most %g, got %.17g", hi, x);
  if (text[0]) fail(key, text);
  return x;
}

long long JsonFields::integer(const char* key) const {
  const nlohmann::json& v = require(key);
  if (!v.is_number_integer())
    fail(key, std::string("expected an integer, got ") +
                  (v.is_number() ? "a fractional number" : jsonTypeName(v)));
  if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(LLONG_MAX))
    fail(key, "out of range");
  return v.get<long long>();
}

bool JsonFields::boolean(const char* key) const {
  const nlohmann::json& v = require(key);
  if (!v.is_boolean()) fail(key, std::string("expected true or false, got ") + jsonTypeName(v));
  return v.get<bool>();
}

int JsonFields::intValue(const char* key) const {
  const long long v = integer(key);
  if (v < INT_MIN || v > INT_MAX) fail(key, "integer out of range");
  return static_cast<int>(v);
}

std::string JsonFields::string(const char* key) const {
  const nlohmann::json& v = require(key);
  if (!v.is_string()) fail(key, std::string("expected a string, got ") + jsonTypeName(v));
  if (const std::string why = stringFieldProblem(v.get_ref<const std::string&>()); !why.empty()) fail(key, why);
  return v.get<std::string>();
}

std::array<double, 2> JsonFields::numberPair(const char* key) const {
  const nlohmann::json& v = require(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    fail(key, "expected an array of two numbers");
  const std::array<double, 2> p{v[0].get<double>(), v[1].get<double>()};
  if (!std::isfinite(p[0]) || !std::isfinite(p[1])) fail(key, "must be finite");
  return p;
}

const nlohmann::json& JsonFields::array(const char* key) const {
  const nlohmann::json& v = require(key);
  if (!v.is_array()) fail(key, std::string("expected an array, got ") + jsonTypeName(v));
  return v;
}

JsonFields JsonFields::object(const char* key) const {
  return JsonFields(require(key), source_, fieldName(key));
}

void JsonFields::rejectUnknown(std::initializer_list<const char*> allowed) const {
  for (const auto& item : j_.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || item.key() == a;
    if (!known) fail(shownText(item.key()).c_str(), "unknown field");
  }
}

}  // namespace mrcr
