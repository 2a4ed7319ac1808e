// Supervisor: limits on whole process groups, waited on with pidfds (see Supervisor.hpp).
#include "experiments/Supervisor.hpp"

#include <poll.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX SIGKILL, not in <csignal>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <set>

#include "experiments/ChildProcess.hpp"
#include "experiments/GroupMemory.hpp"

namespace mrcr::runner {
namespace {

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

Supervisor::Supervisor(std::chrono::milliseconds poll_interval) : poll_interval_(poll_interval) {}

Supervisor::~Supervisor() {
  for (auto& [ticket, child] : children_) {
    signalGroup(child.pid, SIGKILL);
    ::waitpid(child.pid, nullptr, 0);
    ::close(child.pidfd);
  }
}

Supervisor::Ticket Supervisor::start(const std::vector<std::string>& argv, const std::filesystem::path& log,
                                     const ChildLimits& limits) {
  // The kernel's limit sits kKernelHeadroom above the budget: the process image, the thread
  // stacks and the allocator's slack count towards RLIMIT_DATA but not all towards the resident
  // size that the budget is about; past the budget the polling (and judgeSolve's check of the
  // kernel's peak resident size) decide, the kernel only stops what runs away between polls.
  constexpr std::int64_t kKernelHeadroom = std::int64_t{256} << 20;
  std::optional<std::int64_t> data_limit;
  if (limits.memory_bytes) data_limit = *limits.memory_bytes + kKernelHeadroom;
  const SpawnedChild spawned = spawnInOwnGroup(argv, log, data_limit);
  Child child{spawned.pid, spawned.pidfd, limits, Clock::now(), {}, {}, StopReason::None, 0};
  if (limits.wall_s) child.term_at = child.started + seconds(*limits.wall_s);
  const Ticket ticket = next_ticket_++;
  children_.emplace(ticket, child);
  return ticket;
}

void Supervisor::stopAll() {
  const auto now = Clock::now();
  for (auto& [ticket, child] : children_) {
    if (child.stopped_by == StopReason::None) child.stopped_by = StopReason::Shutdown;
    signalGroup(child.pid, SIGTERM);
    child.term_at.reset();
    if (!child.kill_at) child.kill_at = now + seconds(child.limits.grace_s);
  }
}

void Supervisor::enforceLimits(Clock::time_point now) {
  std::set<pid_t> groups;
  for (const auto& [ticket, child] : children_) groups.insert(child.pid);
  const auto resident = groupResidentBytes(groups);
  for (auto& [ticket, child] : children_) {
    const auto it = resident.find(child.pid);
    if (it != resident.end()) child.peak_rss = std::max(child.peak_rss, it->second);
    if (child.limits.memory_bytes && child.peak_rss > *child.limits.memory_bytes &&
        child.stopped_by == StopReason::None) {
      // No grace for memory: the group is still growing and the machine is shared.
      child.stopped_by = StopReason::Memory;
      signalGroup(child.pid, SIGKILL);
      continue;
    }
    if (child.term_at && now >= *child.term_at) {
      if (child.stopped_by == StopReason::None) child.stopped_by = StopReason::WallTime;
      signalGroup(child.pid, SIGTERM);
      child.term_at.reset();
      child.kill_at = now + seconds(child.limits.grace_s);
    }
    if (child.kill_at && now >= *child.kill_at) signalGroup(child.pid, SIGKILL);
  }
}

std::optional<ChildResult> Supervisor::reap(Child& child) {
  int status = 0;
  struct rusage usage {};
  if (::wait4(child.pid, &status, WNOHANG, &usage) != child.pid) return std::nullopt;
  // The leader is gone; helpers it left in the group must not outlive the run.
  signalGroup(child.pid, SIGKILL);
  ::close(child.pidfd);
  ChildResult result;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.stopped_by = child.stopped_by;
  result.wall_s = std::chrono::duration<double>(Clock::now() - child.started).count();
  // ru_maxrss (KiB) covers the leader and the descendants it waited for; polling covers the
  // whole group at once but can miss a short peak between two ticks.
  result.peak_rss_bytes = std::max<std::int64_t>(child.peak_rss, usage.ru_maxrss * 1024LL);
  return result;
}

std::vector<std::pair<Supervisor::Ticket, ChildResult>> Supervisor::wait(std::chrono::milliseconds max_wait) {
  std::vector<std::pair<Ticket, ChildResult>> ended;
  if (!children_.empty()) {
    std::vector<pollfd> fds;
    auto timeout = std::min(max_wait, poll_interval_);
    const auto now = Clock::now();
    for (const auto& [ticket, child] : children_) {
      fds.push_back({child.pidfd, POLLIN, 0});
      for (const auto& deadline : {child.term_at, child.kill_at})
        if (deadline)
          timeout = std::min(timeout, std::max(std::chrono::milliseconds(0),
                                               std::chrono::ceil<std::chrono::milliseconds>(*deadline - now)));
    }
    ::poll(fds.data(), fds.size(), static_cast<int>(timeout.count()));  // EINTR: a signal; fine
  } else {
    ::poll(nullptr, 0, static_cast<int>(max_wait.count()));
  }
  for (auto it = children_.begin(); it != children_.end();) {
    if (auto result = reap(it->second)) {
      ended.emplace_back(it->first, *result);
      it = children_.erase(it);
    } else {
      ++it;
    }
  }
  enforceLimits(Clock::now());
  return ended;
}

}  // namespace mrcr::runner
