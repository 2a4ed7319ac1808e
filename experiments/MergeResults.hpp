// `mrcr merge`: joins the results files of a sweep's shards into one. All
// lines must carry the same sweep id and no run may appear twice, so shards of different sweeps
// (or of a changed config) cannot be mixed. The merged file lists runs sorted by run id, so the
// same shards always merge to the same bytes; the shards' sidecars merge into one sidecar.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mrcr::runner {

struct MergeSummary {
  std::string sweep_id;
  std::size_t runs = 0;
  std::optional<std::size_t> runs_total;  // from the sidecars, when they are there
  std::vector<std::string> torn_files;    // inputs whose torn last line was left out
};

// Throws InputError naming the file and line of the first conflict. Writes `out` atomically.
MergeSummary mergeResults(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out);

// "<dir>/<stem>.sweep.json" for "<dir>/<stem>.jsonl".
std::filesystem::path sidecarOf(const std::filesystem::path& results);

}  // namespace mrcr::runner
