// ConfigField: key-path aware reading of a sweep config (see ConfigField.hpp).
#include "experiments/ConfigField.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "engine/model/InputError.hpp"
#include "instances/io/JsonFields.hpp"

namespace mrcr::runner {
namespace {

std::string quotedAlternatives(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "\"" : "|\"") + c + "\"";
  return out;
}

}  // namespace

ConfigField::ConfigField(const nlohmann::json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

void ConfigField::fail(const std::string& what) const {
  throw InputError(source_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
}

std::string ConfigField::shown(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

void ConfigField::requireObject(std::initializer_list<const char*> known) const {
  if (!value_->is_object()) fail("expected an object, got " + shown(*value_));
  // Not a structured binding: clang 14 (the fuzz build) cannot capture one in the lambda.
  for (const auto& item : value_->items()) {
    const std::string& key = item.key();
    const nlohmann::json& value = item.value();
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      ConfigField(value, source_, path_.empty() ? key : path_ + "." + key)
          .fail("unknown key (known here: " + list + ")");
    }
  }
}

bool ConfigField::has(const char* key) const { return value_->is_object() && value_->contains(key); }

ConfigField ConfigField::operator[](const char* key) const {
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (!has(key)) ConfigField(*value_, source_, child).fail("missing (required)");
  return ConfigField(value_->at(key), source_, child);
}

std::optional<ConfigField> ConfigField::optional(const char* key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::vector<ConfigField> ConfigField::elements() const {
  if (!value_->is_array() || value_->empty()) fail("expected a non-empty array, got " + shown(*value_));
  std::vector<ConfigField> out;
  for (std::size_t i = 0; i < value_->size(); ++i)
    out.emplace_back((*value_)[i], source_, path_ + "[" + std::to_string(i) + "]");
  return out;
}

std::string ConfigField::string() const {
  if (!value_->is_string() || value_->get<std::string>().empty())
    fail("expected a non-empty string, got " + shown(*value_));
  if (const std::string why = stringFieldProblem(value_->get_ref<const std::string&>()); !why.empty()) fail(why);
  return value_->get<std::string>();
}

int ConfigField::integer(int min, int max) const {
  const bool fits = value_->is_number_integer() &&
                    (value_->is_number_unsigned() ? value_->get<unsigned long long>() <= static_cast<unsigned long long>(max)
                                                  : value_->get<long long>() >= min && value_->get<long long>() <= max);
  if (!fits || value_->get<long long>() < min)
    fail("expected an integer " +
         (max == std::numeric_limits<int>::max() ? ">= " + std::to_string(min)
                                                 : "in [" + std::to_string(min) + ", " + std::to_string(max) + "]") +
         ", got " + shown(*value_));
  return value_->get<int>();
}

double ConfigField::number(double min_exclusive, double max) const {
  if (!value_->is_number() || !std::isfinite(value_->get<double>()) ||
      value_->get<double>() <= min_exclusive || value_->get<double>() > max) {
    char bound[64];
    if (max == std::numeric_limits<double>::max()) std::snprintf(bound, sizeof bound, "> %g", min_exclusive);
    else std::snprintf(bound, sizeof bound, "in (%g, %g]", min_exclusive, max);
    fail(std::string("expected a number ") + bound + ", got " + shown(*value_));
  }
  return value_->get<double>();
}

std::string ConfigField::choice(const std::vector<std::string>& choices) const {
  if (value_->is_string() &&
      std::find(choices.begin(), choices.end(), value_->get<std::string>()) != choices.end())
    return value_->get<std::string>();
  fail("expected " + quotedAlternatives(choices) + ", got " + shown(*value_));
}

std::vector<std::string> ConfigField::choices(const std::vector<std::string>& choices) const {
  const std::string expected = "expected " + quotedAlternatives(choices) + "|[" +
                               quotedAlternatives(choices) + ", ...], got " + shown(*value_);
  if (value_->is_string()) {
    if (std::find(choices.begin(), choices.end(), value_->get<std::string>()) == choices.end())
      fail(expected);
    return {value_->get<std::string>()};
  }
  if (!value_->is_array() || value_->empty()) fail(expected);
  std::vector<std::string> out;
  for (const ConfigField& element : elements()) {
    out.push_back(element.choice(choices));
    if (std::count(out.begin(), out.end(), out.back()) > 1) element.fail("listed twice");
  }
  return out;
}

std::vector<int> ConfigField::integerList(int min, int max) const {
  std::vector<int> out;
  if (value_->is_object()) {
    requireObject({"from", "to", "step"});
    const int from = (*this)["from"].integer(min, max);
    const ConfigField toField = (*this)["to"];
    const int to = toField.integer(from, max);
    const auto stepField = optional("step");
    const int step = stepField ? stepField->integer(1) : 1;
    if ((static_cast<long long>(to) - from) / step + 1 > kMaxListLength)
      fail("more than " + std::to_string(kMaxListLength) + " values");
    for (long long v = from; v <= to; v += step) out.push_back(static_cast<int>(v));
    return out;
  }
  if (!value_->is_array() || value_->empty())
    fail("expected a non-empty array of integers or {\"from\", \"to\", \"step\"}, got " +
         shown(*value_));
  std::set<int> seen;
  for (const ConfigField& element : elements()) {
    out.push_back(element.integer(min, max));
    if (!seen.insert(out.back()).second) element.fail("listed twice");
  }
  return out;
}

}  // namespace mrcr::runner
