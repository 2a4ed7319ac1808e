// Markdown tables of sweep results (see Report.hpp).
#include "experiments/Report.hpp"

#include <cmath>
#include <cstdio>
#include <tuple>

#include "experiments/RunGrid.hpp"

namespace mrcr::runner {
namespace {

// How a run's plans were made and used, as a suffix of its planner's name: "" for the paper's
// model, " +sep" for separated planning, " +orca" for executed plans (RunSpec::separation,
// RunSpec::execute; results from before these dimensions have neither key).
std::string settingSuffix(const nlohmann::json& line) {
  std::string suffix;
  if (line.value("separation", "off") == "on") suffix += " +sep";
  if (const std::string e = line.value("execute", "none"); e != "none") suffix += " +" + e;
  return suffix;
}

// A room that is not the generator's default, as a suffix of the kind: "" for the paper's room,
// " w20 m8 e2" for side 20 m, 8 obstacles, 2 exits (RunSpec::size, obstacles, exit_count; results
// from before these dimensions have none of the keys). Rooms that differ are different cells.
std::string roomSuffix(const nlohmann::json& line) {
  std::string suffix;
  if (const auto it = line.find("size"); it != line.end() && it->is_number() && it->get<double>() != 10)
    suffix += " w" + roomSideText(it->get<double>());
  if (const int m = line.value("obstacles", 0); m != 0) suffix += " m" + std::to_string(m);
  if (const int e = line.value("exit_count", 1); e != 1) suffix += " e" + std::to_string(e);
  return suffix;
}

ReportCell cellOf(const nlohmann::json& line) {
  // A planner setting's label (PlannerSpec::label) names its lines; plain runs have none.
  const std::string planner = line.value("label", line.value("planner", "?")) + settingSuffix(line);
  return {line.value("kind", "?") + roomSuffix(line),
          line.value("exit", "?"),
          planner,
          line.value("lookahead", true),
          line.value("robots", 0),
          line.value("objects", 0)};
}

std::string otherStatuses(const std::map<std::string, int>& counts) {
  std::string text;
  for (const auto& [status, count] : counts)
    if (status != "solved") text += (text.empty() ? "" : ", ") + std::to_string(count) + " " + status;
  return text.empty() ? "-" : text;
}

bool solvedWithMakespan(const nlohmann::json& line) {
  return line.value("status", "") == "solved" && line["makespan"].is_number();
}

bool isNumber(const nlohmann::json& line, const char* key) { return line.contains(key) && line[key].is_number(); }

}  // namespace

bool ReportCell::operator<(const ReportCell& o) const {
  // lookahead on before off: the paper's solid lines first
  return std::make_tuple(kind, exit, planner, !lookahead, robots, objects) <
         std::make_tuple(o.kind, o.exit, o.planner, !o.lookahead, o.robots, o.objects);
}

int ReportRow::solved() const {
  const auto it = statuses.find("solved");
  return it == statuses.end() ? 0 : it->second;
}

std::string meanAndSpread(const std::vector<double>& values, const char* format) {
  if (values.empty()) return "-";
  double sum = 0;
  for (double v : values) sum += v;
  const double mean = sum / static_cast<double>(values.size());
  double squares = 0;
  for (double v : values) squares += (v - mean) * (v - mean);
  const double sd = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0;
  char text[64];
  std::snprintf(text, sizeof text, format, mean, sd);
  return text;
}

double computationSeconds(const nlohmann::json& line) {
  const auto stats = line.find("stats");
  if (stats != line.end() && stats->is_object() && stats->contains("wall_s") && (*stats)["wall_s"].is_number())
    return (*stats)["wall_s"].get<double>();
  return line.value("wall_s", 0.0);
}

ReportTables reportTables(const std::vector<nlohmann::json>& lines) {
  std::map<ReportCell, ReportRow> cells;
  // makespan of each solved run by (cell without k, seed, rep) and k, for the speed-up table
  std::map<std::tuple<std::string, std::string, std::string, bool, int, int, int>, std::map<int, double>> paired;
  for (const nlohmann::json& line : lines) {
    const ReportCell c = cellOf(line);
    ReportRow& s = cells[c];
    s.cell = c;
    ++s.runs;
    ++s.statuses[line.value("status", "?")];
    if (!solvedWithMakespan(line)) continue;
    if (line["ratio"].is_number()) s.ratios.push_back(line["ratio"].get<double>());
    s.seconds.push_back(computationSeconds(line));
    paired[{c.kind, c.exit, c.planner, c.lookahead, c.objects, line.value("seed", 0), line.value("rep", 1)}][c.robots] =
        line["makespan"].get<double>();
  }
  ReportTables tables;
  for (auto& [c, row] : cells) tables.rows.push_back(std::move(row));

  // Speed-up of k robots over one: mean over instances solved with both k and k = 1.
  std::map<ReportCell, std::vector<double>> speedups;
  for (const auto& [key, by_k] : paired) {
    const auto one = by_k.find(1);
    if (one == by_k.end()) continue;
    for (const auto& [k, makespan] : by_k)
      if (k != 1 && makespan > 0)
        speedups[{std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), k, std::get<4>(key)}]
            .push_back(one->second / makespan);
  }
  for (auto& [c, values] : speedups) tables.speedups.push_back({c, std::move(values)});
  return tables;
}

std::string markdownReport(const std::vector<nlohmann::json>& lines) {
  const ReportTables tables = reportTables(lines);
  std::string out =
      "| kind | exit | planner | lookahead | k | n | runs | solved | ratio (mean ± sd) | "
      "time s (mean ± sd) | other statuses |\n"
      "|---|---|---|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const ReportRow& s : tables.rows) {
    const ReportCell& c = s.cell;
    out += "| " + c.kind + " | " + c.exit + " | " + c.planner + " | " + (c.lookahead ? "on" : "off") + " | " +
           std::to_string(c.robots) + " | " + std::to_string(c.objects) + " | " + std::to_string(s.runs) + " | " +
           std::to_string(s.solved()) + " | " + meanAndSpread(s.ratios, "%.3f ± %.3f") + " | " +
           meanAndSpread(s.seconds, "%.3g ± %.2g") + " | " + otherStatuses(s.statuses) + " |\n";
  }
  out += executionTable(lines);
  if (!tables.speedups.empty()) {
    out +=
        "\nSpeed-up over one robot (makespan with k = 1 / makespan with k, same instances):\n\n"
        "| kind | exit | planner | lookahead | k | n | pairs | speed-up (mean ± sd) |\n"
        "|---|---|---|---|---:|---:|---:|---:|\n";
    for (const auto& [c, values] : tables.speedups)
      out += "| " + c.kind + " | " + c.exit + " | " + c.planner + " | " + (c.lookahead ? "on" : "off") + " | " +
             std::to_string(c.robots) + " | " + std::to_string(c.objects) + " | " + std::to_string(values.size()) +
             " | " + meanAndSpread(values, "%.2f ± %.2f") + " |\n";
  }
  return out;
}

std::string executionTable(const std::vector<nlohmann::json>& lines) {
  struct Stats {
    std::vector<double> planned, executed, slowdown, separation, stalls;
    int retimed = 0;  // executions completed by the separated re-timing, not reactively
  };
  std::map<ReportCell, Stats> cells;
  for (const nlohmann::json& line : lines) {
    if (line.value("separation", "off") != "on" && line.value("execute", "none") == "none") continue;
    if (!solvedWithMakespan(line)) continue;
    Stats& s = cells[cellOf(line)];
    const double planned = line["makespan"].get<double>();
    s.planned.push_back(planned);
    if (isNumber(line, "executed_makespan")) {
      s.executed.push_back(line["executed_makespan"].get<double>());
      if (planned > 0) s.slowdown.push_back(s.executed.back() / planned);
    }
    if (isNumber(line, "min_separation")) s.separation.push_back(line["min_separation"].get<double>());
    if (isNumber(line, "stalls")) s.stalls.push_back(line["stalls"].get<double>());
    if (line.value("execution_resolution", nlohmann::json()) == "separated re-timing") ++s.retimed;
  }
  if (cells.empty()) return "";
  std::string out =
      "\nPlanned and executed makespans (solved runs; separation: smallest centre distance of two "
      "robots inside, executed plan's when executed):\n\n"
      "| kind | exit | planner | lookahead | k | n | runs | planned makespan | executed makespan | "
      "executed / planned | min separation m | stalls | re-timed |\n"
      "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [c, s] : cells)
    out += "| " + c.kind + " | " + c.exit + " | " + c.planner + " | " + (c.lookahead ? "on" : "off") + " | " +
           std::to_string(c.robots) + " | " + std::to_string(c.objects) + " | " + std::to_string(s.planned.size()) +
           " | " + meanAndSpread(s.planned, "%.1f ± %.1f") + " | " + meanAndSpread(s.executed, "%.1f ± %.1f") + " | " +
           meanAndSpread(s.slowdown, "%.3f ± %.3f") + " | " + meanAndSpread(s.separation, "%.3f ± %.3f") + " | " +
           meanAndSpread(s.stalls, "%.1f ± %.1f") + " | " + std::to_string(s.retimed) + " |\n";
  return out;
}

}  // namespace mrcr::runner
