// `mrcr report RESULTS`: the results of a sweep as markdown tables. One row per cell (instance
// kind and exit, k, planner, lookahead, n): how many runs, how many solved, the optimality ratio
// makespan / T1 (paper Sec. V) and the computation time, each as mean and standard deviation over
// the solved runs. When k = 1 was run too, a second table gives the speed-up of k robots over one
// on the same instances (the paper's Fig. 9 claim). reportTables() is the computation, shared by
// the markdown (markdownReport) and the HTML report (ReportHtml.hpp). Runs with separation or
// execution (docs/experiments.md) are their own cells (planner "greedy +sep", "greedy +orca"),
// and executionTable() sets their planned makespans beside the executed ones.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mrcr::runner {

std::string markdownReport(const std::vector<nlohmann::json>& lines);

// The computation time of a run: the planner's own stats.wall_s when it reported one, else the
// process's wall time measured by the runner.
double computationSeconds(const nlohmann::json& line);

// A cell of the tables; ordered so that a planner's lines for growing n come together.
struct ReportCell {
  std::string kind, exit, planner;
  bool lookahead = true;
  int robots = 0, objects = 0;
  bool operator<(const ReportCell& o) const;
};

struct ReportRow {
  ReportCell cell;
  int runs = 0;
  std::map<std::string, int> statuses;  // status -> runs
  std::vector<double> ratios, seconds;  // of the solved runs
  int solved() const;
};

struct SpeedupRow {
  ReportCell cell;
  std::vector<double> speedups;  // makespan with k = 1 / makespan with k, per instance
};

struct ReportTables {
  std::vector<ReportRow> rows;       // in ReportCell order
  std::vector<SpeedupRow> speedups;  // empty when k = 1 was not run
};

ReportTables reportTables(const std::vector<nlohmann::json>& lines);

// "mean ± sd" with a printf format taking the two (sample sd; 0 for one value); "-" when empty.
std::string meanAndSpread(const std::vector<double>& values, const char* format);

// The markdown table of separated and executed runs (planned beside executed makespan, smallest
// separation, stalls); empty when no line has separation on or an execution. markdownReport
// includes it.
std::string executionTable(const std::vector<nlohmann::json>& lines);

}  // namespace mrcr::runner
