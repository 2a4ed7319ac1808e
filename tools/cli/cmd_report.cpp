// `mrcr report RESULTS...`: markdown tables of sweep results, mean and spread per cell
// (issue #5, item 6; experiments/Report.hpp says what the columns are).
#include <iostream>
#include <memory>

#include "experiments/Report.hpp"
#include "experiments/ResultStore.hpp"
#include "tools/cli/Command.hpp"

namespace {

int runReport(const std::vector<std::string>& inputs) {
  std::vector<nlohmann::json> lines;
  for (const std::string& input : inputs) {
    auto file = mrcr::runner::readResultFile(input);
    if (file.torn_bytes > 0) std::cerr << "mrcr report: " << input << ": torn last line left out\n";
    for (auto& line : file.lines) lines.push_back(std::move(line));
  }
  std::cout << mrcr::runner::markdownReport(lines);
  return 0;
}

mrcr::cli::RegisterCommand reg{"report", "markdown table of sweep results (mean and spread per cell)",
                               [](CLI::App& sub) {
                                 auto inputs = std::make_shared<std::vector<std::string>>();
                                 sub.add_option("results", *inputs, "results files (.jsonl)")->required();
                                 return [inputs] { return runReport(*inputs); };
                               }};

}  // namespace
