// Parsing of the sweep config schema (docs/experiments.md "Config").
#include "experiments/SweepConfig.hpp"

#include <fstream>
#include <sstream>

#include "engine/model/InputError.hpp"
#include "experiments/ConfigField.hpp"

namespace mrcr::runner {
namespace fs = std::filesystem;
namespace {

FamilySpec parseFamily(const ConfigField& f) {
  f.requireObject({"kind", "objects", "seeds", "exit"});
  FamilySpec family;
  family.kind = f["kind"].choice({"cluttered", "scattered", "pile"});
  family.objects = f["objects"].integerList(1);
  family.seeds = f["seeds"].integerList(0);
  family.exits = f.has("exit") ? f["exit"].choices({"narrow", "wide"})
                               : std::vector<std::string>{"narrow"};
  return family;
}

PlannerSpec parsePlanner(const ConfigField& f, const PlannerCheck& isKnownPlanner) {
  PlannerSpec planner;
  std::optional<ConfigField> nameField;
  if (f.json().is_string()) {
    nameField = f;
    planner.lookahead = {true};
  } else {
    f.requireObject({"name", "label", "lookahead", "options"});
    if (auto label = f.optional("label")) planner.label = label->string();
    if (auto options = f.optional("options")) {
      if (!options->json().is_object())
        options->fail("expected an object of planner options, got " + ConfigField::shown(options->json()));
      for (const auto& [key, value] : options->json().items()) {
        const ConfigField option = (*options)[key.c_str()];
        if (!value.is_primitive() || value.is_null())
          option.fail("expected a number, string or boolean, got " + ConfigField::shown(value));
      }
      planner.options = options->json();
    }
    nameField = f["name"];
    planner.lookahead.clear();
    if (auto la = f.optional("lookahead")) {
      for (const std::string& v : la->choices({"on", "off"})) planner.lookahead.push_back(v == "on");
    } else {
      planner.lookahead = {true};
    }
  }
  planner.name = nameField->string();
  if (planner.label.empty()) planner.label = planner.name;
  if (isKnownPlanner && !isKnownPlanner(planner.name))
    nameField->fail("unknown planner \"" + planner.name + "\"");
  return planner;
}

}  // namespace

SweepConfig parseSweepConfig(const nlohmann::json& document, const std::string& source,
                             const std::filesystem::path& base_dir,
                             const PlannerCheck& isKnownPlanner) {
  const ConfigField root(document, source);
  root.requireObject({"name", "description", "families", "robots", "planners", "time_limit_s",
                      "memory_limit_mb", "threads", "repetitions", "grace_s", "instances_dir",
                      "separation", "execute"});
  SweepConfig config;
  config.source = source;
  config.document = document;
  config.name = root.has("name") ? root["name"].string()
                                 : std::filesystem::path(source).stem().string();
  if (auto d = root.optional("description")) d->string();
  for (const ConfigField& f : root["families"].elements()) config.families.push_back(parseFamily(f));
  config.robots = root["robots"].integerList(1);
  for (const ConfigField& f : root["planners"].elements()) {
    config.planners.push_back(parsePlanner(f, isKnownPlanner));
    for (std::size_t i = 0; i + 1 < config.planners.size(); ++i)
      if (config.planners[i].label == config.planners.back().label)
        f.fail("planner label \"" + config.planners.back().label + "\" is also planners[" +
               std::to_string(i) + "]: give each setting its own \"label\"");
  }
  if (auto s = root.optional("separation")) {
    config.separation.clear();
    for (const std::string& v : s->choices({"off", "on"})) config.separation.push_back(v == "on");
  }
  if (auto e = root.optional("execute")) config.execute = e->choices({"none", "orca"});
  if (auto t = root.optional("time_limit_s")) config.time_limit_s = t->number(0);
  if (auto m = root.optional("memory_limit_mb")) config.memory_limit_mb = m->integer(1);
  if (auto t = root.optional("threads")) config.threads = t->integer(1);
  if (auto r = root.optional("repetitions")) config.repetitions = r->integer(1);
  if (auto g = root.optional("grace_s")) config.grace_s = g->number(0);
  if (auto dir = root.optional("instances_dir")) {
    config.instances_dir = fs::absolute(base_dir / dir->string()).lexically_normal();
    if (!std::filesystem::is_directory(*config.instances_dir))
      dir->fail("not a directory: " + config.instances_dir->string());
  }
  return config;
}

SweepConfig loadSweepConfig(const std::string& path, const PlannerCheck& isKnownPlanner) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset; people need a line and column.
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i, ++column)
      if (text[i] == '\n') ++line, column = 0;
    throw InputError(path + ": line " + std::to_string(line) + ", column " +
                     std::to_string(column) + ": malformed JSON");
  }
  const auto base_dir = std::filesystem::path(path).parent_path();
  return parseSweepConfig(document, path, base_dir, isKnownPlanner);
}

}  // namespace mrcr::runner
