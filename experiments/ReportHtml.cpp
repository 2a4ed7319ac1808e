// ReportHtml: see ReportHtml.hpp.
#include "experiments/ReportHtml.hpp"

#include <cmath>
#include <map>
#include <tuple>

#include "experiments/Report.hpp"
#include "experiments/SvgChart.hpp"
#include "instances/render/SvgPrimitives.hpp"

namespace mrcr::runner {
namespace {

// Text and attribute values in the page: the same escaping as the SVG pictures.
using svg::escapeXml;

// The page's whole style; short enough to stay here rather than in a template file.
constexpr const char* kStyle = R"css(
body { font: 14px sans-serif; margin: 24px auto; max-width: 1200px; color: #111; padding: 0 16px; }
h1 { font-size: 20px; } h2 { font-size: 16px; margin-top: 28px; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; font-size: 12px; margin: 8px 0; }
th, td { border: 1px solid #ccc; padding: 2px 6px; } td.n { text-align: right; font-variant-numeric: tabular-nums; }
th { background: #f2f2f2; } pre { background: #f6f6f6; padding: 8px; font-size: 12px; overflow-x: auto; }
.figures { display: flex; flex-wrap: wrap; gap: 12px; } figure { margin: 0; }
)css";

std::string cellText(const std::string& s, bool numeric = false) {
  return std::string(numeric ? "<td class=\"n\">" : "<td>") + escapeXml(s) + "</td>";
}

struct MeanSd {
  double mean = 0, sd = 0;
};

MeanSd meanSd(const std::vector<double>& v) {
  MeanSd m;
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    for (double x : v) m.sd += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(m.sd / static_cast<double>(v.size() - 1));
  }
  return m;
}

std::string sourcesSection(const std::vector<ReportSource>& sources) {
  std::string out;
  for (const ReportSource& s : sources) {
    out += "<h2>Results file " + escapeXml(s.results_path) + "</h2>\n";
    if (s.sidecar.is_null()) {
      out += "<p>No sidecar (results.sweep.json) beside it: config and environment unknown.</p>\n";
      continue;
    }
    out += "<p>sweep " + escapeXml(s.sidecar.value("sweep", "?")) + ", " +
           std::to_string(s.sidecar.value("runs_total", 0)) + " runs in the grid</p>\n";
    const auto sessions = s.sidecar.find("sessions");
    if (sessions != s.sidecar.end() && sessions->is_array() && !sessions->empty()) {
      // Columns: every key any session has, so a newer sidecar's fields show too.
      std::map<std::string, int> keys;
      for (const auto& session : *sessions)
        if (session.is_object())
          for (const auto& [k, v] : session.items()) keys[k] = 0;
      out += "<table><tr>";
      for (const auto& [k, unused] : keys) out += "<th>" + escapeXml(k) + "</th>";
      out += "</tr>\n";
      for (const auto& session : *sessions) {
        out += "<tr>";
        for (const auto& [k, unused] : keys) {
          const auto v = session.find(k);
          out += cellText(v == session.end() ? "" : v->is_string() ? v->get<std::string>() : v->dump());
        }
        out += "</tr>\n";
      }
      out += "</table>\n";
    }
    if (s.sidecar.contains("config"))
      out += "<details><summary>config (" + escapeXml(s.sidecar.value("config_file", "")) + ")</summary><pre>" +
             escapeXml(s.sidecar["config"].dump(2)) + "</pre></details>\n";
  }
  return out;
}

std::string tablesSection(const ReportTables& t) {
  std::string out =
      "<h2 id=\"tables\">Runs per cell</h2>\n<table><tr><th>kind</th><th>exit</th><th>planner</th><th>lookahead</th>"
      "<th>k</th><th>n</th><th>runs</th><th>solved</th><th>ratio (mean ± sd)</th>"
      "<th>time s (mean ± sd)</th><th>other statuses</th></tr>\n";
  for (const ReportRow& r : t.rows) {
    std::string others;
    for (const auto& [status, count] : r.statuses)
      if (status != "solved") others += (others.empty() ? "" : ", ") + std::to_string(count) + " " + status;
    const ReportCell& c = r.cell;
    out += "<tr>" + cellText(c.kind) + cellText(c.exit) + cellText(c.planner) + cellText(c.lookahead ? "on" : "off") +
           cellText(std::to_string(c.robots), true) + cellText(std::to_string(c.objects), true) +
           cellText(std::to_string(r.runs), true) + cellText(std::to_string(r.solved()), true) +
           cellText(meanAndSpread(r.ratios, "%.3f ± %.3f"), true) +
           cellText(meanAndSpread(r.seconds, "%.3g ± %.2g"), true) + cellText(others.empty() ? "-" : others) +
           "</tr>\n";
  }
  out += "</table>\n";
  if (t.speedups.empty()) return out;
  out +=
      "<h2>Speed-up over one robot</h2>\n<p>makespan with k = 1 / makespan with k, on the same instances</p>\n"
      "<table><tr><th>kind</th><th>exit</th><th>planner</th><th>lookahead</th><th>k</th><th>n</th>"
      "<th>pairs</th><th>speed-up (mean ± sd)</th></tr>\n";
  for (const SpeedupRow& s : t.speedups) {
    const ReportCell& c = s.cell;
    out += "<tr>" + cellText(c.kind) + cellText(c.exit) + cellText(c.planner) + cellText(c.lookahead ? "on" : "off") +
           cellText(std::to_string(c.robots), true) + cellText(std::to_string(c.objects), true) +
           cellText(std::to_string(s.speedups.size()), true) +
           cellText(meanAndSpread(s.speedups, "%.2f ± %.2f"), true) + "</tr>\n";
  }
  return out + "</table>\n";
}

// Ratio and time against n: one chart pair per (kind, exit, k), a series per planner setting.
std::string figuresSection(const ReportTables& t) {
  using Group = std::tuple<std::string, std::string, int>;
  std::map<Group, std::map<std::pair<std::string, bool>, std::vector<const ReportRow*>>> groups;
  std::map<std::string, std::size_t> colourOf;  // planner -> colour, in name order over the report
  for (const ReportRow& r : t.rows) {
    groups[{r.cell.kind, r.cell.exit, r.cell.robots}][{r.cell.planner, r.cell.lookahead}].push_back(&r);
    colourOf[r.cell.planner] = 0;
  }
  std::size_t next = 0;
  for (auto& [planner, colour] : colourOf) colour = next++;
  std::string out = "<h2 id=\"figures\">Figures</h2>\n<div class=\"figures\">\n";
  for (const auto& [group, bySeries] : groups) {
    const auto& [kind, exit, k] = group;
    const std::string cell =
        std::string(kind).append(", ").append(exit).append(" exit, k = ").append(std::to_string(k));
    Chart ratio{cell + ": makespan / T1", "n (objects)", "optimality ratio", false, false, {}};
    Chart time{cell + ": computation time", "n (objects)", "time (s)", true, false, {}};
    for (const auto& [series, rows] : bySeries) {
      const std::string name = series.first + (series.second ? "" : " (no lookahead)");
      const std::string colour = seriesColour(colourOf[series.first]);
      ChartSeries r{name, colour, !series.second, {}}, s{name, colour, !series.second, {}};
      for (const ReportRow* row : rows) {
        if (!row->ratios.empty()) {
          const MeanSd m = meanSd(row->ratios);
          r.points.push_back({static_cast<double>(row->cell.objects), m.mean, m.sd});
        }
        if (!row->seconds.empty()) {
          const MeanSd m = meanSd(row->seconds);
          s.points.push_back({static_cast<double>(row->cell.objects), m.mean, m.sd});
        }
      }
      ratio.series.push_back(std::move(r));
      time.series.push_back(std::move(s));
    }
    out += "<figure>" + svgChart(ratio) + "</figure>\n<figure>" + svgChart(time) + "</figure>\n";
  }
  return out + "</div>\n";
}

// Planned against executed makespan, a series per planner; empty when no row has both.
std::string executedSection(const std::vector<nlohmann::json>& lines) {
  std::map<std::string, ChartSeries> series;
  for (const nlohmann::json& line : lines) {
    double executed = 0;
    if (!line.contains("makespan") || !line["makespan"].is_number() || !hasExecutedMakespan(line, executed)) continue;
    const std::string planner = line.value("label", line.value("planner", "?"));
    series[planner].points.push_back({line["makespan"].get<double>(), executed, 0});
  }
  if (series.empty()) return "";
  Chart chart{"planned against executed makespan", "planned makespan (s)", "executed makespan (s)", false, true, {}};
  // colours in planner-name order, as in the figures above
  for (auto& [name, s] : series) {
    s.name = name;
    s.colour = seriesColour(chart.series.size());
    chart.series.push_back(std::move(s));
  }
  return "<h2 id=\"executed\">Planned against executed</h2>\n"
         "<p>Each point is one run; above the diagonal, execution took longer than planned.</p>\n<figure>" +
         svgChart(chart, 520, 360) + "</figure>\n";
}

}  // namespace

bool hasExecutedMakespan(const nlohmann::json& line, double& makespan) {
  if (const auto it = line.find("executed_makespan"); it != line.end() && it->is_number()) {
    makespan = it->get<double>();
    return true;
  }
  if (const auto it = line.find("executed");
      it != line.end() && it->is_object() && it->contains("makespan") && (*it)["makespan"].is_number()) {
    makespan = (*it)["makespan"].get<double>();
    return true;
  }
  return false;
}

std::string htmlReport(const std::vector<nlohmann::json>& lines, const std::vector<ReportSource>& sources) {
  std::string title = "MRCR sweep report";
  if (!sources.empty() && sources.front().sidecar.is_object() && sources.front().sidecar.contains("name"))
    title += ": " + sources.front().sidecar.value("name", "");
  const ReportTables tables = reportTables(lines);
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escapeXml(title) +
         "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" + escapeXml(title) + "</h1>\n<p>" +
         std::to_string(lines.size()) +
         " runs. Ratio = makespan / T1, the single-robot optimum (paper Sec. V); mean ± sample sd over the solved "
         "runs.</p>\n" +
         sourcesSection(sources) + figuresSection(tables) + executedSection(lines) + tablesSection(tables) +
         "</body>\n</html>\n";
}

}  // namespace mrcr::runner
