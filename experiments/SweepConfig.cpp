// Parsing of the sweep config schema (docs/experiments.md "Config").
#include "experiments/SweepConfig.hpp"

#include <algorithm>
#include <cctype>
#include "engine/model/InputError.hpp"

#include "engine/model/ObjectSet.hpp"
#include "engine/planner/Solve.hpp"
#include "instances/io/JsonFields.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr::runner {
namespace fs = std::filesystem;
namespace {

// One integer or an integer list (JsonFields::integerList): a room dimension is often fixed.
std::vector<int> integers(const JsonFields& f, int min, int max) {
  return f.json().is_number() ? std::vector<int>{f.asInteger(min, max)} : f.integerList(min, max);
}

// Room sides in m: one number or a non-empty list of distinct numbers in [4, 1000], the range
// `mrcr generate --size` accepts (tools/cli/cmd_generate.cpp), so that no generation is refused.
std::vector<double> roomSizes(const JsonFields& f) {
  constexpr double kMin = 4, kMax = 1000;
  auto one = [&](const JsonFields& v) {
    const double side = v.asNumber(0, kMax);
    if (side < kMin) v.fail("expected a room side in [4, 1000] m, got " + JsonFields::shown(v.json()));
    return side;
  };
  if (f.json().is_number()) return {one(f)};
  std::vector<double> out;
  for (const JsonFields& v : f.elements()) {
    out.push_back(one(v));
    if (std::count(out.begin(), out.end(), out.back()) > 1) v.fail("listed twice");
  }
  return out;
}

FamilySpec parseFamily(const JsonFields& f) {
  f.rejectUnknown({"kind", "objects", "seeds", "exit", "size", "obstacles", "exit_count"});
  FamilySpec family;
  family.kind = f.field("kind").choice({"cluttered", "scattered", "pile"});
  family.objects = f.field("objects").integerList(1);  // as `mrcr generate --objects`
  family.seeds = f.field("seeds").integerList(0);
  family.exits = f.has("exit") ? f.field("exit").choices({"narrow", "wide"}) : std::vector<std::string>{"narrow"};
  if (auto s = f.optional("size")) family.sizes = roomSizes(*s);
  if (auto m = f.optional("obstacles")) family.obstacles = integers(*m, 0, 256);  // as `generate --obstacles`
  if (auto e = f.optional("exit_count"))
    family.exit_counts = integers(*e, 1, 8);  // as `generate --exits` (up to 8 exits on the walls)
  return family;
}

// A sweep's name becomes a folder under results/ and part of Slurm job names: one path
// component of plain characters, so it can neither leave the output folder nor break a script.
bool plainName(const std::string& name) {
  return !name.empty() && name.size() <= 100 && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_' || c == '.'; });
}

std::string parseName(const JsonFields& f) {
  std::string name = f.asString();
  if (!plainName(name))
    f.fail("expected letters, digits, '-', '_' or '.' (at most 100, not \".\" or \"..\"), got " +
           JsonFields::shown(f.json()));
  return name;
}

PlannerSpec parsePlanner(const JsonFields& f, const PlannerCheck& isKnownPlanner,
                         const PlannerOptionsCheck& checkOptions) {
  PlannerSpec planner;
  std::optional<JsonFields> nameField;
  if (f.json().is_string()) {
    nameField = f;
    planner.lookahead = {true};
  } else {
    f.rejectUnknown({"name", "label", "lookahead", "options"});
    if (auto label = f.optional("label")) planner.label = label->asString();
    if (auto options = f.optional("options")) {
      if (!options->json().is_object())
        options->fail("expected an object of planner options, got " + JsonFields::shown(options->json()));
      for (const auto& [key, value] : options->json().items())
        if (!value.is_primitive() || value.is_null())
          options->fail(shownText(key).c_str(),
                        "expected a number, string or boolean, got " + JsonFields::shown(value));
      planner.options = options->json();
    }
    nameField = f.field("name");
    planner.lookahead.clear();
    if (auto la = f.optional("lookahead")) {
      for (const std::string& v : la->choices({"on", "off"})) planner.lookahead.push_back(v == "on");
    } else {
      planner.lookahead = {true};
    }
  }
  planner.name = nameField->asString();
  if (planner.label.empty()) planner.label = planner.name;
  if (isKnownPlanner && !isKnownPlanner(planner.name))
    nameField->fail("unknown planner \"" + shownText(planner.name) + "\"");
  if (checkOptions) {
    try {
      checkOptions(planner.name, planner.options);
    } catch (const InputError& e) {
      (f.has("options") ? f.field("options") : *nameField).fail(e.what());
    }
  }
  return planner;
}

}  // namespace

SweepConfig parseSweepConfig(const nlohmann::json& document, const std::string& source,
                             const std::filesystem::path& base_dir, const PlannerCheck& isKnownPlanner,
                             const PlannerOptionsCheck& checkOptions) {
  const JsonFields root = JsonFields::value(document, source, "");
  root.rejectUnknown({"name", "description", "families", "robots", "planners", "time_limit_s", "memory_limit_mb",
                      "threads", "repetitions", "grace_s", "instances_dir", "separation", "execute"});
  SweepConfig config;
  config.source = source;
  config.document = document;
  config.name = root.has("name") ? parseName(root.field("name")) : std::filesystem::path(source).stem().string();
  if (!root.has("name") && !plainName(config.name))
    root.fail("the file's name is not a plain sweep name (letters, digits, '-', '_', '.'): give a \"name\"");
  if (auto d = root.optional("description")) d->asString();
  for (const JsonFields& f : root.field("families").elements()) config.families.push_back(parseFamily(f));
  config.robots = root.field("robots").integerList(1, kMaxRobots);  // as `mrcr solve --robots`
  for (const JsonFields& f : root.field("planners").elements()) {
    config.planners.push_back(parsePlanner(f, isKnownPlanner, checkOptions));
    for (std::size_t i = 0; i + 1 < config.planners.size(); ++i)
      if (config.planners[i].label == config.planners.back().label)
        f.fail("planner label \"" + config.planners.back().label + "\" is also planners[" + std::to_string(i) +
               "]: give each setting its own \"label\"");
  }
  if (auto s = root.optional("separation")) {
    config.separation.clear();
    for (const std::string& v : s->choices({"off", "on"})) config.separation.push_back(v == "on");
  }
  if (auto e = root.optional("execute")) config.execute = e->choices({"none", "orca"});
  // The same bounds as `mrcr solve` (tools/cli/cmd_solve.cpp), so that no run is refused.
  if (auto t = root.optional("time_limit_s")) config.time_limit_s = t->asNumber(0, 3.2e7);
  if (auto m = root.optional("memory_limit_mb")) config.memory_limit_mb = m->asInteger(1, 1'000'000'000);
  if (auto t = root.optional("threads")) config.threads = t->asInteger(1, 1024);
  if (auto r = root.optional("repetitions")) config.repetitions = r->asInteger(1, 100'000);
  if (auto g = root.optional("grace_s")) config.grace_s = g->asNumber(0, 86'400);
  // The grid is expanded in memory; a config whose lists multiply past this is a typo.
  constexpr double kMaxRuns = 10'000'000;
  double instances = 0, settings = 0;
  for (const FamilySpec& f : config.families)
    instances += double(f.objects.size()) * double(f.seeds.size()) * double(f.exits.size()) *
                 double(f.sizes.size() * f.obstacles.size() * f.exit_counts.size());
  for (const PlannerSpec& p : config.planners) settings += double(p.lookahead.size());
  if (const double runs = instances * settings * double(config.robots.size()) *
                          double(config.separation.size() * config.execute.size()) * config.repetitions;
      runs > kMaxRuns)
    root.fail("the grid has " + std::to_string(static_cast<long long>(runs)) + " runs, more than " +
              std::to_string(static_cast<long long>(kMaxRuns)));
  if (auto dir = root.optional("instances_dir")) {
    config.instances_dir = fs::absolute(base_dir / dir->asString()).lexically_normal();
    if (!std::filesystem::is_directory(*config.instances_dir))
      dir->fail("not a directory: " + config.instances_dir->string());
  }
  return config;
}

SweepConfig loadSweepConfig(const std::string& path, const PlannerCheck& isKnownPlanner,
                            const PlannerOptionsCheck& checkOptions) {
  const auto base_dir = std::filesystem::path(path).parent_path();
  return parseSweepConfig(loadJsonFile(path), path, base_dir, isKnownPlanner, checkOptions);
}

}  // namespace mrcr::runner
