// The results of a sweep: a JSON Lines file, one line per finished run.
// A line is appended in one write(2) and fsync'ed before the next run's result is, so a sweep
// killed at any moment (even kill -9, even a power cut) leaves every finished run recorded and
// at worst a torn last line, which the next open detects and cuts off. Resuming skips the runs
// already recorded; a run is never recorded twice.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace mrcr::runner {

// The complete lines of a results file. A last line without its newline, or one that does not
// parse, is a torn write: it is reported in torn_bytes and left out. Any other bad line, a line
// without "run"/"sweep" or a run recorded twice is an InputError naming the file and line.
struct ResultFile {
  std::vector<nlohmann::json> lines;
  std::size_t valid_bytes = 0;  // the file's length up to the end of the last complete line
  std::size_t torn_bytes = 0;
};
ResultFile readResultFile(const std::filesystem::path& path);

class ResultStore {
 public:
  // Opens or creates `path` for appending, locked against a second sweep writing it, and cuts
  // off a torn last line. Throws InputError if a line belongs to another sweep.
  ResultStore(const std::filesystem::path& path, const std::string& sweep_id);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  bool recorded(const std::string& run_id) const { return recorded_.count(run_id) > 0; }
  std::size_t size() const { return recorded_.size(); }
  std::size_t cutTornBytes() const { return torn_bytes_; }
  // Appends `line` (which must carry the store's sweep id and a new run id) durably.
  void append(const nlohmann::json& line);

 private:
  std::filesystem::path path_;
  std::string sweep_id_;
  int fd_ = -1;
  std::set<std::string> recorded_;
  std::size_t torn_bytes_ = 0;
};

}  // namespace mrcr::runner
