// Writing the sbatch array, merge and submit scripts (see SlurmScript.hpp).
#include "experiments/SlurmScript.hpp"

#include <cmath>

#include "engine/model/InputError.hpp"
#include "experiments/RunGrid.hpp"
#include "experiments/Sweep.hpp"
#include "instances/io/AtomicFile.hpp"

namespace mrcr::runner {
namespace fs = std::filesystem;
namespace {

constexpr double kPerRunOverheadS = 60;  // start-up, T1, validation: generous on purpose
constexpr int kRunnerMemoryMb = 512;     // the sweep process itself, plus the validator's headroom

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void writeScript(const fs::path& path, const std::string& text) {
  writeFileAtomically(path.string(), text, 0755);  // scripts: executable
}

}  // namespace

std::string slurmTaskTime(const SweepConfig& config, std::size_t runs_per_task, int jobs_per_task) {
  if (!config.time_limit_s) return "";
  const double per_run = *config.time_limit_s + 2 * config.grace_s + kPerRunOverheadS;
  const double rounds = std::ceil(static_cast<double>(runs_per_task) / jobs_per_task);
  const long total = static_cast<long>(std::ceil(rounds * per_run)) + 300;  // 5 min of slack
  char text[32];
  std::snprintf(text, sizeof text, "%ld-%02ld:%02ld:%02ld", total / 86400, (total % 86400) / 3600, (total % 3600) / 60,
                total % 60);
  return text;
}

SlurmScripts emitSlurm(const SweepConfig& config, std::size_t runs, const SlurmOptions& options) {
  if (runs == 0) throw InputError(config.source + ": the sweep has no runs");
  if (options.max_array < 1) throw InputError("--max-array: expected at least 1");
  SlurmScripts scripts;
  scripts.tasks = static_cast<int>(std::min<std::size_t>(runs, options.max_array));
  scripts.runs_per_task = (runs + scripts.tasks - 1) / scripts.tasks;
  fs::create_directories(options.script_dir / "logs");
  scripts.array_script = options.script_dir / "sweep.sbatch";
  scripts.merge_script = options.script_dir / "merge.sbatch";
  scripts.submit_script = options.script_dir / "submit.sh";
  const std::string logs = (fs::absolute(options.script_dir) / "logs").string();

  std::string extra;
  for (const std::string& arg : options.sbatch_args) extra += "#SBATCH " + arg + "\n";

  std::string array = "#!/bin/bash\n";
  array += "# Sweep " + config.name + ": " + std::to_string(runs) + " runs in " + std::to_string(scripts.tasks) +
           " array tasks (at most " + std::to_string(scripts.runs_per_task) + " runs each); task I runs shard I/" +
           std::to_string(scripts.tasks) + ".\n# Written by `mrcr sweep --emit-slurm`; " +
           "a requeued task resumes its shard.\n";
  array += "#SBATCH --job-name=mrcr-" + config.name + "\n";
  array += "#SBATCH --array=0-" + std::to_string(scripts.tasks - 1) + "\n";
  array += "#SBATCH --ntasks=1\n";
  array += "#SBATCH --cpus-per-task=" + std::to_string(config.threads * options.jobs_per_task) + "\n";
  if (config.memory_limit_mb)
    array +=
        "#SBATCH --mem=" + std::to_string(options.jobs_per_task * (*config.memory_limit_mb) + kRunnerMemoryMb) + "M\n";
  if (const std::string time = slurmTaskTime(config, scripts.runs_per_task, options.jobs_per_task); !time.empty())
    array += "#SBATCH --time=" + time + "\n";
  array += "#SBATCH --output=" + logs + "/sweep-%A_%a.log\n" + extra;
  array += "set -euo pipefail\n";
  array += "exec " + shellQuote(options.mrcr) + " sweep " + shellQuote(options.config.string()) +
           " --shard \"${SLURM_ARRAY_TASK_ID}/" + std::to_string(scripts.tasks) + "\" --jobs " +
           std::to_string(options.jobs_per_task) + " -o " + shellQuote(options.out_dir.string()) + "\n";
  writeScript(scripts.array_script, array);

  std::string merge = "#!/bin/bash\n";
  merge += "# Merges the shards of sweep " + config.name +
           " once every array task has succeeded (submitted with --dependency=afterok).\n";
  merge += "#SBATCH --job-name=mrcr-" + config.name + "-merge\n";
  merge += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  merge += "#SBATCH --output=" + logs + "/merge-%j.log\n" + extra;
  merge += "set -euo pipefail\n";
  merge += "exec " + shellQuote(options.mrcr) + " merge --require-complete -o " +
           shellQuote(sweepLayout(options.out_dir, Shard{}).results.string());
  for (int i = 0; i < scripts.tasks; ++i)
    merge += " \\\n  " + shellQuote(sweepLayout(options.out_dir, Shard{i, scripts.tasks}).results.string());
  merge += "\n";
  writeScript(scripts.merge_script, merge);

  const std::string submit =
      "#!/bin/bash\n"
      "# Submits the sweep's array job and the merge job that runs after it; prints both ids.\n"
      "set -euo pipefail\n"
      "here=$(cd \"$(dirname \"$0\")\" && pwd)\n"
      "array=$(sbatch --parsable \"$here/sweep.sbatch\")\n"
      "array=${array%%;*}\n"
      "merge=$(sbatch --parsable --dependency=afterok:\"$array\" \"$here/merge.sbatch\")\n"
      "echo \"array=$array merge=${merge%%;*}\"\n";
  writeScript(scripts.submit_script, submit);
  return scripts;
}

}  // namespace mrcr::runner
