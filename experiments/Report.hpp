// `mrcr report RESULTS` (issue #5, item 6): the results of a sweep as markdown tables. One row
// per cell (instance kind and exit, k, planner, lookahead, n): how many runs, how many solved,
// the optimality ratio makespan / T1 (paper Sec. V) and the computation time, each as mean and
// standard deviation over the solved runs. When k = 1 was run too, a second table gives the
// speed-up of k robots over one on the same instances (the paper's Fig. 9 claim).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mrcr::runner {

std::string markdownReport(const std::vector<nlohmann::json>& lines);

// The computation time of a run: the planner's own stats.wall_s when it reported one, else the
// process's wall time measured by the runner.
double computationSeconds(const nlohmann::json& line);

}  // namespace mrcr::runner
