// The engine's one output-file writer (see AtomicFile.hpp for the rules per kind of target).
#include "instances/io/AtomicFile.hpp"

#include <fcntl.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX kill(), not in <csignal>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "engine/model/InputError.hpp"

namespace mrcr {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxSymlinkHops = 40;  // as the kernel's ELOOP limit

[[noreturn]] void fail(const std::string& path, const std::string& step, int err) {
  throw InputError(path + ": cannot write: " + step + ": " + std::strerror(err));
}

std::string host() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  std::string out = name;
  for (char& c : out)
    if (c == '-' || c == '/') c = '_';  // '-' separates the fields of a temporary's name
  return out.empty() ? "host" : out;
}

// ".<name>.tmp-<host>-<pid>-<n>": the host keeps a writer on another machine of a shared file
// system from judging this process dead by its pid.
std::string temporaryName(const std::string& base, unsigned n) {
  static const std::string self = host();
  return "." + base + ".tmp-" + self + "-" + std::to_string(::getpid()) + "-" + std::to_string(n);
}

// Follows symbolic links to the file they finally name (which may not exist yet).
fs::path resolveLinks(const std::string& path) {
  fs::path p(path);
  for (int hop = 0; hop <= kMaxSymlinkHops; ++hop) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return p;
      fail(path, "stat " + p.string(), errno);
    }
    if (!S_ISLNK(st.st_mode)) return p;
    std::error_code ec;
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) fail(path, "read link " + p.string(), ec.value());
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  fail(path, "follow links", ELOOP);
}

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

void writeAll(int fd, const std::string& contents, const std::string& path) {
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw std::system_error(err, std::generic_category(), path);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

// A character device is written in place: replacing /dev/null with a file would break the
// machine, and writing to a terminal is what the user asked for. So is a pipe that has a reader
// (`-o /dev/stdout | jq`); a FIFO without one is refused rather than waited on (O_NONBLOCK
// gives ENXIO instead of blocking).
void writeThrough(const std::string& path, const std::string& contents, bool fifo) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY | (fifo ? O_NONBLOCK : 0));
  if (fd < 0 && fifo && errno == ENXIO)
    throw InputError(path + ": cannot write: is a FIFO with no reader, not a regular file (refusing to replace it)");
  if (fd < 0) fail(path, "open", errno);
  if (fifo) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  try {
    writeAll(fd, contents, path);
  } catch (const std::system_error& e) {
    fail(path, "write", e.code().value());
  }
  if (::close(fd) != 0) fail(path, "close", errno);
}

}  // namespace

void removeStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  const std::string prefix = ".tmp-" + host() + "-";
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(prefix);
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    const std::string rest = name.substr(at + prefix.size());  // "<pid>-<n>"
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos) continue;
    pid_t pid = 0;
    try {
      pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
    } catch (const std::exception&) {
      continue;
    }
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) ::unlink(it->path().c_str());
  }
}

void writeFileAtomically(const std::string& path, const std::string& contents, std::optional<mode_t> mode) {
  if (path.empty()) throw InputError("output file: empty path");
  // What the path names, links followed by the kernel (which also knows /proc's magic links,
  // such as /dev/stdout on a pipe).
  struct stat named {};
  if (::stat(path.c_str(), &named) == 0 && (S_ISCHR(named.st_mode) || S_ISFIFO(named.st_mode)))
    return writeThrough(path, contents, S_ISFIFO(named.st_mode));
  const fs::path target = resolveLinks(path);
  struct stat old {};
  const bool exists = ::stat(target.c_str(), &old) == 0;
  if (!exists && errno != ENOENT) fail(path, "stat", errno);
  if (exists && !S_ISREG(old.st_mode))
    throw InputError(path + ": cannot write: is " + std::string(kindOf(old.st_mode)) +
                     ", not a regular file (refusing to replace it)");

  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  removeStaleTemporaries(dir);
  static std::atomic<unsigned> counter{0};
  std::string tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = (dir / temporaryName(target.filename().string(), counter.fetch_add(1))).string();
    // 0666 (not mkstemp's 0600): the umask decides a new file's permissions, as for any output.
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode.value_or(0666));
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) fail(path, "create a temporary file in " + dir.string(), errno);

  auto abandon = [&](const std::string& step, int err) {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, step, err);
  };
  if (exists) {
    // The old file's permissions and (best effort: only root may give a file away) owner.
    if (::fchmod(fd, old.st_mode & 07777) != 0) abandon("keep permissions", errno);
    if (::geteuid() == 0 && ::fchown(fd, old.st_uid, old.st_gid) != 0) {
      // the new file stays root's: still correct content, and nothing else can be done
    }
  } else if (mode && ::fchmod(fd, *mode) != 0) {
    abandon("set permissions", errno);
  }
  try {
    writeAll(fd, contents, path);
  } catch (const std::system_error& e) {
    fd = -1;  // closed by writeAll
    abandon("write", e.code().value());
  }
  if (::fsync(fd) != 0 && errno != EINVAL) abandon("flush to disk", errno);
  if (::close(fd) != 0) {
    fd = -1;
    abandon("close", errno);
  }
  fd = -1;
  if (std::rename(tmp.c_str(), target.c_str()) != 0) abandon("rename over " + target.string(), errno);
}

}  // namespace mrcr
