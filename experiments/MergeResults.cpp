// Merging shard results and their sidecars (see MergeResults.hpp).
#include "experiments/MergeResults.hpp"

#include <map>

#include "engine/model/InputError.hpp"
#include "experiments/ResultStore.hpp"
#include "instances/io/AtomicFile.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr::runner {
namespace fs = std::filesystem;
namespace {

void writeAtomically(const fs::path& path, const std::string& text) {
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  writeFileAtomically(path.string(), text);
}

// The shards' sidecars as one: the first one's config, every shard's sessions.
std::optional<nlohmann::json> mergeSidecars(const std::vector<fs::path>& inputs, const std::string& sweep_id) {
  std::optional<nlohmann::json> merged;
  for (const fs::path& input : inputs) {
    const fs::path path = sidecarOf(input);
    if (!fs::exists(path)) continue;
    const nlohmann::json sidecar = loadJsonFile(path.string());
    if (!sidecar.is_object() || !sidecar.contains("sweep") || !sidecar["sweep"].is_string())
      throw InputError(path.string() + ": not a sweep sidecar (no \"sweep\" id)");
    if (sidecar.value("sweep", "") != sweep_id)
      throw InputError(path.string() + ": belongs to sweep " + sidecar.value("sweep", "?") + ", the results to sweep " +
                       sweep_id);
    if (!merged) {
      merged = sidecar;
      (*merged)["shard"] = nullptr;
      (*merged)["sessions"] = nlohmann::json::array();
      merged->erase("runs_in_slice");
    }
    for (nlohmann::json session : sidecar.value("sessions", nlohmann::json::array())) {
      session["shard"] = sidecar.value("shard", nlohmann::json());
      (*merged)["sessions"].push_back(session);
    }
  }
  return merged;
}

}  // namespace

fs::path sidecarOf(const fs::path& results) {
  fs::path sidecar = results;
  return sidecar.replace_extension(".sweep.json");
}

MergeSummary mergeResults(const std::vector<fs::path>& inputs, const fs::path& out) {
  if (inputs.empty()) throw InputError("merge: no results files given");
  MergeSummary summary;
  std::map<std::string, std::pair<nlohmann::json, std::string>> by_run;  // run -> (line, where)
  for (const fs::path& input : inputs) {
    if (fs::exists(out) && fs::equivalent(input, out)) throw InputError(input.string() + ": is also the output file");
    ResultFile file = readResultFile(input);
    if (file.torn_bytes > 0) summary.torn_files.push_back(input.string());
    std::size_t number = 0;
    for (nlohmann::json& line : file.lines) {
      ++number;
      const std::string where = input.string() + ":" + std::to_string(number);
      const std::string sweep = line["sweep"];
      if (summary.sweep_id.empty()) summary.sweep_id = sweep;
      if (sweep != summary.sweep_id)
        // NOLINTNEXTLINE(performance-inefficient-string-concatenation): one message, built as it is thrown
        throw InputError(where + ": belongs to sweep " + sweep + ", the files before it to sweep " + summary.sweep_id +
                         " (results of different sweeps cannot be merged)");
      const std::string run = line["run"];
      if (auto it = by_run.find(run); it != by_run.end())
        // NOLINTNEXTLINE(performance-inefficient-string-concatenation): one message, built as it is thrown
        throw InputError(where + ": run " + run + " is also in " + it->second.second);
      by_run.emplace(run, std::make_pair(std::move(line), where));
    }
  }
  std::string text;
  for (const auto& [run, entry] : by_run)
    text += entry.first.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  summary.runs = by_run.size();
  std::optional<nlohmann::json> sidecar;
  if (!summary.sweep_id.empty()) sidecar = mergeSidecars(inputs, summary.sweep_id);
  if (sidecar && (*sidecar)["runs_total"].is_number_unsigned())
    summary.runs_total = (*sidecar)["runs_total"].get<std::size_t>();
  writeAtomically(out, text);
  if (sidecar) writeAtomically(sidecarOf(out), sidecar->dump(2) + "\n");
  return summary;
}

}  // namespace mrcr::runner
