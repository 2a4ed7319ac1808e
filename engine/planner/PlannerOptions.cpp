// PlannerOptions: the one parser and checker of planner options (PlannerOptions.hpp).
#include "engine/planner/PlannerOptions.hpp"

#include <climits>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/model/InputError.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr {
namespace {

std::string shortNumber(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}

std::string joined(const std::vector<std::string>& names, const char* sep) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : sep) + n;
  return s;
}

// The value as the user wrote it, bounded: the message is one line whatever was given.
std::string shown(const nlohmann::json& v) { return shownText(v.is_string() ? v.get<std::string>() : v.dump(), 60); }

std::string rangeWords(const OptionSpec& s, const char* what) {
  const bool low = std::isfinite(s.min), high = std::isfinite(s.max);
  if (low && high) return std::string(what) + " from " + shortNumber(s.min) + " to " + shortNumber(s.max);
  if (low) return std::string(what) + " >= " + shortNumber(s.min);
  if (high) return std::string(what) + " <= " + shortNumber(s.max);
  return what;
}

// Why `v` is not a value of `s` ("" when it is), in the words "planner P expects ...".
std::string problem(const OptionSpec& s, const nlohmann::json& v) {
  switch (s.type) {
    case OptionType::Bool: return v.is_boolean() ? "" : "true or false";
    case OptionType::Int: {
      // Read as long long (PlannerOptions::integer): larger unsigned values are out of range.
      const bool fits =
          v.is_number_integer() &&
          !(v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(LLONG_MAX));
      const bool ok = fits && double(v.get<long long>()) >= s.min && double(v.get<long long>()) <= s.max;
      return ok ? "" : rangeWords(s, "an integer");
    }
    case OptionType::Double: {
      const bool ok =
          v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() >= s.min && v.get<double>() <= s.max;
      return ok ? "" : rangeWords(s, "a finite number");
    }
    case OptionType::Enum:
      for (const auto& c : s.choices)
        if (v.is_string() && v.get<std::string>() == c) return "";
      return joined(s.choices, " or ");
    case OptionType::String: return v.is_string() ? "" : "a string";
  }
  return "?";
}

}  // namespace

const char* toString(OptionType t) {
  switch (t) {
    case OptionType::Bool: return "bool";
    case OptionType::Int: return "int";
    case OptionType::Double: return "double";
    case OptionType::String: return "string";
    case OptionType::Enum: return "enum";
  }
  return "?";
}

OptionSpec OptionSpec::flag(std::string name, bool def, std::string doc) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionType::Bool;
  s.default_value = def;
  s.doc = std::move(doc);
  return s;
}

OptionSpec OptionSpec::integer(std::string name, long long def, long long min, long long max, std::string doc) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionType::Int;
  s.default_value = def;
  s.min = double(min);
  s.max = double(max);
  s.doc = std::move(doc);
  return s;
}

OptionSpec OptionSpec::integer(std::string name, long long def, long long min, std::string doc) {
  OptionSpec s = integer(std::move(name), def, min, 0, std::move(doc));
  s.max = std::numeric_limits<double>::infinity();
  return s;
}

OptionSpec OptionSpec::number(std::string name, double def, double min, double max, std::string doc) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionType::Double;
  s.default_value = def;
  s.min = min;
  s.max = max;
  s.doc = std::move(doc);
  return s;
}

OptionSpec OptionSpec::oneOf(std::string name, std::string def, std::vector<std::string> choices, std::string doc) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionType::Enum;
  s.default_value = std::move(def);
  s.choices = std::move(choices);
  s.doc = std::move(doc);
  return s;
}

OptionSpec OptionSpec::text(std::string name, std::string def, std::string doc,
                            std::function<std::string(const std::string&)> check) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionType::String;
  s.default_value = std::move(def);
  s.doc = std::move(doc);
  s.check = std::move(check);
  return s;
}

std::string OptionSpec::rangeText() const {
  switch (type) {
    case OptionType::Bool: return "true|false";
    case OptionType::Int:
    case OptionType::Double: {
      const std::string lo = std::isfinite(min) ? shortNumber(min) : "",
                        hi = std::isfinite(max) ? shortNumber(max) : "";
      return lo.empty() && hi.empty() ? "any" : lo + ".." + hi;
    }
    case OptionType::Enum: return joined(choices, "|");
    case OptionType::String: return "text";
  }
  return "?";
}

const nlohmann::json& PlannerOptions::at(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("planner option '" + name + "' is not declared");
  return *it;
}

bool PlannerOptions::flag(const std::string& name) const {
  const auto& v = at(name);
  if (!v.is_boolean()) throw std::logic_error("planner option '" + name + "' is not a bool");
  return v.get<bool>();
}

long long PlannerOptions::integer(const std::string& name) const {
  const auto& v = at(name);
  if (!v.is_number_integer()) throw std::logic_error("planner option '" + name + "' is not an int");
  return v.get<long long>();
}

double PlannerOptions::number(const std::string& name) const {
  const auto& v = at(name);
  if (!v.is_number()) throw std::logic_error("planner option '" + name + "' is not a number");
  return v.get<double>();
}

const std::string& PlannerOptions::text(const std::string& name) const {
  const auto& v = at(name);
  if (!v.is_string()) throw std::logic_error("planner option '" + name + "' is not a string");
  return v.get_ref<const std::string&>();
}

PlannerOptions parsePlannerOptions(const std::string& planner, const OptionSchema& schema,
                                   const nlohmann::json& given) {
  if (!given.is_null() && !given.is_object())
    throw InputError("options of planner " + planner + ": expected an object of KEY: VALUE");
  nlohmann::json values = nlohmann::json::object();
  for (const auto& spec : schema) values[spec.name] = spec.default_value;
  if (given.is_null()) return PlannerOptions(std::move(values));
  for (const auto& [key, value] : given.items()) {
    const OptionSpec* spec = nullptr;
    for (const auto& s : schema)
      if (s.name == key) spec = &s;
    const std::string option = "--option " + shownText(key, 60);
    // NOLINTBEGIN(performance-inefficient-string-concatenation): each message below is built
    // once, on the way to a throw that ends the loop.
    if (!spec) {
      if (schema.empty()) throw InputError(option + ": planner " + planner + " takes no options");
      std::vector<std::string> known;
      for (const auto& s : schema) known.push_back(s.name);
      throw InputError(option + ": unknown option of planner " + planner + " (known: " + joined(known, ", ") + ")");
    }
    if (const std::string want = problem(*spec, value); !want.empty())
      throw InputError(option + ": planner " + planner + " expects " + want + ", got " + shown(value));
    // NOLINTEND(performance-inefficient-string-concatenation)
    if (spec->check)
      if (const std::string why = spec->check(value.get<std::string>()); !why.empty()) throw InputError(why);
    // A double given as an integer ("exploration=1") is stored as the double it means.
    values[key] = spec->type == OptionType::Double ? nlohmann::json(value.get<double>()) : value;
  }
  return PlannerOptions(std::move(values));
}

}  // namespace mrcr
