// `mrcr report RESULTS`: the results of a sweep as markdown tables. One row
// per cell (instance kind and exit, k, planner, lookahead, n): how many runs, how many solved,
// the optimality ratio makespan / T1 (paper Sec. V) and the computation time, each as mean and
// standard deviation over the solved runs. When k = 1 was run too, a second table gives the
// speed-up of k robots over one on the same instances (the paper's Fig. 9 claim). Runs with
// separation or execution (docs/experiments.md) are their own cells, and a third table sets their
// planned makespans beside the executed ones.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mrcr::runner {

std::string markdownReport(const std::vector<nlohmann::json>& lines);

// The computation time of a run: the planner's own stats.wall_s when it reported one, else the
// process's wall time measured by the runner.
double computationSeconds(const nlohmann::json& line);

// The table of separated and executed runs (planned beside executed makespan, smallest
// separation, stalls); empty when no line has separation on or an execution. markdownReport
// includes it.
std::string executionTable(const std::vector<nlohmann::json>& lines);

}  // namespace mrcr::runner
