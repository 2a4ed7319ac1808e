// `mrcr report RESULTS... [--html -o report.html]`: markdown tables of sweep results, mean and
// spread per cell (experiments/Report.hpp says what the columns are); with --html, one
// self-contained page with the sweep's config, environment, tables and figures
// (experiments/ReportHtml.hpp).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "engine/model/InputError.hpp"
#include "experiments/MergeResults.hpp"
#include "experiments/Report.hpp"
#include "experiments/ReportHtml.hpp"
#include "experiments/ResultStore.hpp"
#include "instances/io/AtomicFile.hpp"
#include "tools/cli/Command.hpp"

namespace {

struct ReportArgs {
  std::vector<std::string> inputs;
  bool html = false;   // --html: write the page instead of printing markdown
  std::string output;  // -o: the page's file (required with --html)
};

nlohmann::json readSidecar(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw mrcr::InputError(path.string() + ": not a sweep sidecar (malformed JSON)");
  }
}

int runReport(const ReportArgs& a) {
  if (a.html && a.output.empty()) throw mrcr::InputError("report --html needs -o FILE.html");
  if (!a.html && !a.output.empty()) throw mrcr::InputError("report -o is for --html (markdown goes to stdout)");
  std::vector<nlohmann::json> lines;
  std::vector<mrcr::runner::ReportSource> sources;
  for (const std::string& input : a.inputs) {
    auto file = mrcr::runner::readResultFile(input);
    if (file.torn_bytes > 0) std::cerr << "mrcr report: " << input << ": torn last line left out\n";
    for (auto& line : file.lines) lines.push_back(std::move(line));
    if (a.html) sources.push_back({input, readSidecar(mrcr::runner::sidecarOf(input))});
  }
  if (a.html)
    mrcr::writeFileAtomically(a.output, mrcr::runner::htmlReport(lines, sources));
  else
    std::cout << mrcr::runner::markdownReport(lines);
  return 0;
}

mrcr::cli::RegisterCommand reportCommand{
    "report", "tables of sweep results (mean and spread per cell); --html: a page to send", [](CLI::App& sub) {
      auto a = std::make_shared<ReportArgs>();
      sub.add_option("results", a->inputs, "results files (.jsonl)")->required();
      sub.add_flag("--html", a->html, "write one self-contained HTML page (needs -o)");
      sub.add_option("-o,--output", a->output, "HTML file to write (with --html)");
      return [a] { return runReport(*a); };
    }};

}  // namespace
