// ReportHtml: `mrcr report RESULTS --html`: one self-contained HTML file to send: the sweep's
// config and environment (the sidecar <results>.sweep.json beside each results file), the
// tables of Report.hpp (mean ± sd per cell, speed-up over one robot), and figures as inline SVG
// (SvgChart.hpp): the optimality ratio and the computation time against n, one chart per
// instance kind, exit and k, a line per planner (dashed: lookahead off; paper Sec. V, Figs. 8-9);
// and, when result rows carry an executed makespan (MODEL.md "Motion": an executed plan is a
// separated one), planned against executed makespan. What the rows do not carry is not drawn.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mrcr::runner {

struct ReportSource {
  std::string results_path;
  nlohmann::json sidecar;  // null when the results file has none beside it
};

std::string htmlReport(const std::vector<nlohmann::json>& lines, const std::vector<ReportSource>& sources);

// The executed makespan a result row carries, if any: "executed_makespan", or "makespan" inside
// an "executed" object (rows of sweeps that also execute their plans).
bool hasExecutedMakespan(const nlohmann::json& line, double& makespan);

}  // namespace mrcr::runner
