// PlannerOptions: the options a planner declares (name, type, default, range, doc) and the one
// parser that checks what a user gave against them (`mrcr solve --option KEY=VALUE`, a sweep
// config's `options`, checkPlannerOptions). Fast Downward's plugin options: the planner's file
// says what it takes, and nothing else in the engine knows. `mrcr planners NAME` prints the table.
#pragma once
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mrcr {

enum class OptionType { Bool, Int, Double, String, Enum };

const char* toString(OptionType t);

// The implicitly declared constructors are noexcept because those of every member (std::string,
// nlohmann::json, std::vector, std::function) are: bugprone-exception-escape is wrong here.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct OptionSpec {
  std::string name;
  OptionType type = OptionType::String;
  nlohmann::json default_value;
  // Int and Double: the inclusive range. Double values must also be finite.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // Enum: the accepted names
  std::string doc;
  // String: a check of what the type cannot say (astar's list of planner names); returns the
  // whole one-line problem ("--option incumbent: unknown planner 'x' ..."), "" when fine.
  std::function<std::string(const std::string& value)> check;

  static OptionSpec flag(std::string name, bool def, std::string doc);
  static OptionSpec integer(std::string name, long long def, long long min, long long max, std::string doc);
  static OptionSpec integer(std::string name, long long def, long long min, std::string doc);  // no maximum
  static OptionSpec number(std::string name, double def, double min, double max, std::string doc);
  static OptionSpec oneOf(std::string name, std::string def, std::vector<std::string> choices, std::string doc);
  static OptionSpec text(std::string name, std::string def, std::string doc,
                         std::function<std::string(const std::string&)> check = {});

  // "integer 1..1000000", "true|false", "bounds|machines|paper|blind", ...: for the table.
  std::string rangeText() const;
};

using OptionSchema = std::vector<OptionSpec>;

// The checked options of one solve: every declared option, given or defaulted.
class PlannerOptions {
 public:
  PlannerOptions() = default;
  explicit PlannerOptions(nlohmann::json values) : values_(std::move(values)) {}
  // Each throws std::logic_error when `name` is not declared with that type (a planner bug).
  bool flag(const std::string& name) const;
  long long integer(const std::string& name) const;
  double number(const std::string& name) const;
  const std::string& text(const std::string& name) const;  // String and Enum
  // Every option with its value, for a plan's stats.
  const nlohmann::json& values() const { return values_; }

 private:
  const nlohmann::json& at(const std::string& name) const;
  nlohmann::json values_ = nlohmann::json::object();
};

// Checks `given` (a JSON object, as `--option` builds it) against `schema`; throws InputError
// "--option KEY: ..." naming the option and what planner `planner` expects.
PlannerOptions parsePlannerOptions(const std::string& planner, const OptionSchema& schema, const nlohmann::json& given);

}  // namespace mrcr
