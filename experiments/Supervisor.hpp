// Supervisor: runs many child processes at once and holds each to its limits: at
// the wall-time limit the child's whole process group gets SIGTERM and, one grace
// later, SIGKILL; a group whose resident memory exceeds its budget gets SIGKILL at once. It is
// single-threaded: one poll() on the children's pidfds wakes it when any child ends, and one
// /proc pass per tick measures every group.
#pragma once
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mrcr::runner {

struct ChildLimits {
  std::optional<double> wall_s;              // SIGTERM to the group after this long
  double grace_s = 5;                        // then SIGKILL after this much more
  std::optional<std::int64_t> memory_bytes;  // SIGKILL when the group's RSS exceeds it
};

enum class StopReason { None, WallTime, Memory, Shutdown };

struct ChildResult {
  int exit_code = -1;                        // when the child exited by itself
  int signal = 0;                            // when a signal ended it
  StopReason stopped_by = StopReason::None;  // the runner's doing, if any
  double wall_s = 0;
  std::int64_t peak_rss_bytes = 0;  // max of polled group RSS and wait4's ru_maxrss
};

class Supervisor {
 public:
  using Ticket = std::uint64_t;

  explicit Supervisor(std::chrono::milliseconds poll_interval = std::chrono::milliseconds(50));
  ~Supervisor();  // SIGKILLs and reaps whatever still runs
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  Ticket start(const std::vector<std::string>& argv, const std::filesystem::path& log, const ChildLimits& limits);
  // Blocks until a child ends, `max_wait` passes or a signal handler runs; returns the children
  // that ended (their process groups have been SIGKILLed, so no straggler outlives its run).
  std::vector<std::pair<Ticket, ChildResult>> wait(std::chrono::milliseconds max_wait);
  // SIGTERM to every group now, SIGKILL one grace later; they end with StopReason::Shutdown.
  void stopAll();
  std::size_t running() const { return children_.size(); }

 private:
  using Clock = std::chrono::steady_clock;
  struct Child {
    pid_t pid;
    int pidfd;
    ChildLimits limits;
    Clock::time_point started;
    std::optional<Clock::time_point> term_at, kill_at;
    StopReason stopped_by = StopReason::None;
    std::int64_t peak_rss = 0;
  };
  void enforceLimits(Clock::time_point now);
  std::optional<ChildResult> reap(Child& child);

  std::chrono::milliseconds poll_interval_;
  std::map<Ticket, Child> children_;
  Ticket next_ticket_ = 1;
};

}  // namespace mrcr::runner
