// JsonFields: strict field-by-field reading with messages naming file and field (JsonFields.hpp).
#include "instances/io/JsonFields.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

#include "engine/model/InputError.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr {
namespace {

std::string quotedAlternatives(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "\"" : "|\"") + c + "\"";
  return out;
}

}  // namespace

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

JsonFields::JsonFields(AnyValue, const nlohmann::json& j, std::string source, std::string path)
    : j_(&j), source_(std::move(source)), path_(std::move(path)) {}

JsonFields::JsonFields(const nlohmann::json& j, std::string source, std::string path)
    : JsonFields(AnyValue{}, j, std::move(source), std::move(path)) {
  if (!j_->is_object())
    throw InputError(source_ + ": " + (path_.empty() ? std::string("top level") : path_) +
                     ": expected an object, got " + jsonTypeName(*j_));
}

JsonFields JsonFields::value(const nlohmann::json& j, std::string source, std::string path) {
  return JsonFields(AnyValue{}, j, std::move(source), std::move(path));
}

std::string JsonFields::fieldName(const char* key) const {
  return path_.empty() ? std::string(key) : path_ + "." + key;
}

void JsonFields::fail(const char* key, const std::string& problem) const {
  throw InputError(source_ + ": " + fieldName(key) + ": " + problem);
}

void JsonFields::fail(const std::string& problem) const {
  throw InputError(source_ + ": " + (path_.empty() ? "" : path_ + ": ") + problem);
}

std::string JsonFields::shown(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

const nlohmann::json& JsonFields::require(const char* key) const {
  if (!j_->is_object()) fail("expected an object, got " + shown(*j_));
  const auto it = j_->find(key);
  if (it == j_->end()) fail(key, "missing required field");
  return *it;
}

// ---- Fields of an object, by key.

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
  if (!(x > lo))
    std::snprintf(text, sizeof text, "must be greater than %g, got %.17g", lo, x);
  else if (!(x <= hi))
    std::snprintf(text, sizeof text, "must be at most %g, got %.17g", hi, x);
  if (text[0]) fail(key, text);
  return x;
}

long long JsonFields::integer(const char* key) const {
  const nlohmann::json& v = require(key);
  if (!v.is_number_integer())
    fail(key, std::string("expected an integer, got ") + (v.is_number() ? "a fractional number" : jsonTypeName(v)));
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

JsonFields JsonFields::object(const char* key) const { return JsonFields(require(key), source_, fieldName(key)); }

JsonFields JsonFields::field(const char* key) const {
  return JsonFields(AnyValue{}, require(key), source_, fieldName(key));
}

std::optional<JsonFields> JsonFields::optional(const char* key) const {
  if (!has(key)) return std::nullopt;
  return field(key);
}

void JsonFields::rejectUnknown(std::initializer_list<const char*> allowed) const {
  if (!j_->is_object()) fail("expected an object, got " + shown(*j_));
  for (const auto& item : j_->items()) {
    bool known = false;
    for (const char* a : allowed) known = known || item.key() == a;
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    fail(shownText(item.key()).c_str(), "unknown field (known here: " + list + ")");
  }
}

// ---- The value itself.

std::vector<JsonFields> JsonFields::elements() const {
  if (!j_->is_array() || j_->empty()) fail("expected a non-empty array, got " + shown(*j_));
  std::vector<JsonFields> out;
  for (std::size_t i = 0; i < j_->size(); ++i)
    out.push_back(JsonFields(AnyValue{}, (*j_)[i], source_, path_ + "[" + std::to_string(i) + "]"));
  return out;
}

std::string JsonFields::asString() const {
  if (!j_->is_string() || j_->get_ref<const std::string&>().empty())
    fail("expected a non-empty string, got " + shown(*j_));
  if (const std::string why = stringFieldProblem(j_->get_ref<const std::string&>()); !why.empty()) fail(why);
  return j_->get<std::string>();
}

int JsonFields::asInteger(int min, int max) const {
  const nlohmann::json& v = *j_;
  const bool fits = v.is_number_integer() &&
                    (v.is_number_unsigned() ? v.get<unsigned long long>() <= static_cast<unsigned long long>(max)
                                            : v.get<long long>() >= min && v.get<long long>() <= max);
  if (!fits || v.get<long long>() < min)
    fail("expected an integer " +
         (max == std::numeric_limits<int>::max() ? ">= " + std::to_string(min)
                                                 : "in [" + std::to_string(min) + ", " + std::to_string(max) + "]") +
         ", got " + shown(v));
  return v.get<int>();
}

double JsonFields::asNumber(double min_exclusive, double max) const {
  const nlohmann::json& v = *j_;
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= min_exclusive || v.get<double>() > max) {
    char bound[64];
    if (max == std::numeric_limits<double>::max())
      std::snprintf(bound, sizeof bound, "> %g", min_exclusive);
    else
      std::snprintf(bound, sizeof bound, "in (%g, %g]", min_exclusive, max);
    fail(std::string("expected a number ") + bound + ", got " + shown(v));
  }
  return v.get<double>();
}

std::string JsonFields::choice(const std::vector<std::string>& choices) const {
  if (j_->is_string() && std::find(choices.begin(), choices.end(), j_->get_ref<const std::string&>()) != choices.end())
    return j_->get<std::string>();
  fail("expected " + quotedAlternatives(choices) + ", got " + shown(*j_));
}

std::vector<std::string> JsonFields::choices(const std::vector<std::string>& choices) const {
  const std::string expected =
      "expected " + quotedAlternatives(choices) + "|[" + quotedAlternatives(choices) + ", ...], got " + shown(*j_);
  if (j_->is_string()) {
    if (std::find(choices.begin(), choices.end(), j_->get_ref<const std::string&>()) == choices.end()) fail(expected);
    return {j_->get<std::string>()};
  }
  if (!j_->is_array() || j_->empty()) fail(expected);
  std::vector<std::string> out;
  for (const JsonFields& element : elements()) {
    out.push_back(element.choice(choices));
    if (std::count(out.begin(), out.end(), out.back()) > 1) element.fail("listed twice");
  }
  return out;
}

std::vector<int> JsonFields::integerList(int min, int max) const {
  std::vector<int> out;
  if (j_->is_object()) {
    rejectUnknown({"from", "to", "step"});
    const int from = field("from").asInteger(min, max);
    const int to = field("to").asInteger(from, max);
    const auto step_field = optional("step");
    const int step = step_field ? step_field->asInteger(1) : 1;
    if ((static_cast<long long>(to) - from) / step + 1 > kMaxListLength)
      fail("more than " + std::to_string(kMaxListLength) + " values");
    for (long long v = from; v <= to; v += step) out.push_back(static_cast<int>(v));
    return out;
  }
  if (!j_->is_array() || j_->empty())
    fail("expected a non-empty array of integers or {\"from\", \"to\", \"step\"}, got " + shown(*j_));
  std::set<int> seen;
  for (const JsonFields& element : elements()) {
    out.push_back(element.asInteger(min, max));
    if (!seen.insert(out.back()).second) element.fail("listed twice");
  }
  return out;
}

}  // namespace mrcr
