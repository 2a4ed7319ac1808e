// JSON Lines results with durable appends and torn-line recovery (see ResultStore.hpp).
#include "experiments/ResultStore.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <map>
#include <system_error>

#include "engine/model/InputError.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr::runner {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void throwIoErrno(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

void writeAll(int fd, const std::string& bytes, const fs::path& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throwIoErrno("writing " + path.string());
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

ResultFile readResultFile(const fs::path& path) {
  const std::string text = readInputFile(path.string());

  ResultFile file;
  std::map<std::string, std::size_t> line_of_run;
  std::size_t start = 0, number = 0;
  while (start < text.size()) {
    ++number;
    const std::size_t end = text.find('\n', start);
    const bool last = end == std::string::npos || end + 1 == text.size();
    const std::string where = path.string() + ":" + std::to_string(number);
    nlohmann::json line;
    bool parsed = end != std::string::npos;
    if (parsed) {
      try {
        line = parseJson(text.substr(start, end - start), "");
      } catch (const InputError& e) {
        // what() is ": <position>: <problem>" for the empty source name.
        if (!last)
          throw InputError(where + ": not a JSON line" + e.what() + " (the file is damaged: remove that line)");
        parsed = false;
      }
    }
    if (!parsed) {
      file.torn_bytes = text.size() - start;
      break;
    }
    if (!line.is_object() || !line.contains("run") || !line["run"].is_string() || !line.contains("sweep") ||
        !line["sweep"].is_string())
      throw InputError(where + ": not a result line (no \"run\" and \"sweep\" ids)");
    const std::string run = line["run"];
    if (auto [it, fresh] = line_of_run.emplace(run, number); !fresh)
      // NOLINTNEXTLINE(performance-inefficient-string-concatenation): one message, built as it is thrown
      throw InputError(where + ": run " + run + " is already recorded at line " + std::to_string(it->second));
    file.lines.push_back(std::move(line));
    start = end + 1;
    file.valid_bytes = start;
  }
  return file;
}

ResultStore::ResultStore(const fs::path& path, const std::string& sweep_id) : path_(path), sweep_id_(sweep_id) {
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throwIoErrno("cannot open " + path.string());
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw InputError(path.string() + ": another sweep is writing this file");
  }
  try {
    const ResultFile file = readResultFile(path);
    for (const nlohmann::json& line : file.lines) {
      if (line["sweep"] != sweep_id)
        throw InputError(path.string() + ": holds results of sweep " + line["sweep"].get<std::string>() +
                         ", not of this config's sweep " + sweep_id +
                         " (the config changed: write to another output folder)");
      recorded_.insert(line["run"].get<std::string>());
    }
    torn_bytes_ = file.torn_bytes;
    if (torn_bytes_ > 0 && ::ftruncate(fd_, static_cast<off_t>(file.valid_bytes)) != 0)
      throwIoErrno("cannot truncate " + path.string());
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

ResultStore::~ResultStore() {
  if (fd_ >= 0) ::close(fd_);  // also releases the lock
}

void ResultStore::append(const nlohmann::json& line) {
  const std::string run = line.at("run");
  if (line.at("sweep") != sweep_id_ || recorded_.count(run))
    throw std::logic_error("ResultStore::append: run " + run + " is foreign or already recorded");
  // Replace, not throw, on bad UTF-8: a solver log quoted in "error" may hold any bytes.
  writeAll(fd_, line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", path_);
  if (::fsync(fd_) != 0) throwIoErrno("fsync " + path_.string());
  recorded_.insert(run);
}

}  // namespace mrcr::runner
